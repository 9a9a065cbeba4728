format: nanoswarm-gain-profile
version: 1
name: soft
description: softer position loop
params:
  posCtl.kpX: 2
  posCtl.kdX: 1.5
  attCtl.kpX: 200
