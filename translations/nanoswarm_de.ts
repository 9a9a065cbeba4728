<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de" sourcelanguage="en">
<context>
    <name>ns::widgets</name>
    <message>
        <source>locked</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>crashed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tumbled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>armed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>flying</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>can fly</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>can be armed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not ready</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>link lost — landing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>link lost — check power and radio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>locked — reboot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>e-stopped — reset before flying</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>crashed — recover or reboot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tumbled — set it upright</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>battery empty — land now</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>battery empty — replace</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mocap lost — landing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no mocap — check markers and cameras</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>battery low — land</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>battery low — charge</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>weak link — check radio and channel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>high latency — fewer vehicles per radio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mocap stale — check cameras</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>connecting…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not connected — connect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>collision — backing off</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>taking off</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>landing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no position — check mocap rigid body</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ready — take off</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ns::widgets::PlotPanel</name>
    <message>
        <source>Pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Freeze the plot; samples keep being recorded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clear</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show only samples that arrive from now on</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time window</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Auto y</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>time relative to newest sample [s]</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ns::widgets::SwarmTableModel</name>
    <message>
        <source>armed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>disarmed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Vehicle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>State</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What to do</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Battery</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Link</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Latency</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mocap age</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Armed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Position</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>nsui::MainWindow</name>
    <message>
        <source>Go-to</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Actions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Take off</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Land</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Go to…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Grid</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Circle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>◀ Prev</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Next ▶</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>All</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>E-STOP  (Space / Esc)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Swarm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>E-STOP all</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Plots</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mocap %1 Hz (expected ≥ 50)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 link lost</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 latency %2 ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 ack rate %2 %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 mocap %2 ms old</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>⚠ Link health: </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mocap %1 Hz · worst link %2 %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Go to — cf%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Target: all vehicles</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Target: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>station::AxisMonitorModel</name>
    <message>
        <source>no gamepad</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 °/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 m/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>device axis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Axis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Input</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Raw</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shaped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Command</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>station::MappingEditorModel</name>
    <message>
        <source>cancelled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is the e-stop input; pick another for %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 → %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>; now unbound: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the e-stop must stay bound; bind it to another input instead</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 and %2 share %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>move the stick the positive way…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>press a button…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Action</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Input</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Invert</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Deadband</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Expo</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
