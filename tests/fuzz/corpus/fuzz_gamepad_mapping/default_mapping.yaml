# nanoswarm gamepad action mapping (docs/gamepad.md). Copy to
# $XDG_CONFIG_HOME/nanoswarm/gamepad.yaml (~/.config/nanoswarm/gamepad.yaml) to change it, or
# use the mapping editor. Sources are SDL GameController names: leftx lefty rightx righty
# lefttrigger righttrigger, a b x y back guide start leftstick rightstick leftshoulder
# rightshoulder dpup dpdown dpleft dpright misc1 paddle1..4 touchpad, or none.
# SDL's stick y is positive DOWN and x positive RIGHT, hence the inverts.
# Mode 2: left stick = height and yaw, right stick = forward/back and left/right.
version: 1
x: {source: righty, invert: true, deadband: 0.05, expo: 0.3}    # forward (+x)
y: {source: rightx, invert: true, deadband: 0.05, expo: 0.3}    # left (+y)
z: {source: lefty, invert: true, deadband: 0.05, expo: 0.3}     # up
yaw: {source: leftx, invert: true, deadband: 0.05, expo: 0.3}   # counter-clockwise
takeoff: {source: y}
land: {source: a}
estop: {source: b}               # works in every mode; must stay bound
engage_manual: {source: rightshoulder}
next_target: {source: dpright}
prev_target: {source: dpleft}
