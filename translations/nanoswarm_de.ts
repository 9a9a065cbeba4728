<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de" sourcelanguage="en">
<context>
    <name>main</name>
    <message>
        <source>Crazyflie swarm ground station</source>
        <translation>Bodenstation für Crazyflie-Schwärme</translation>
    </message>
    <message>
        <source>Swarm file (Crazyswarm crazyflies.yaml).</source>
        <translation>Schwarmdatei (Crazyswarm crazyflies.yaml).</translation>
    </message>
    <message>
        <source>Run N simulated vehicles (default 4).</source>
        <translation>N simulierte Drohnen starten (Standard: 4).</translation>
    </message>
</context>
<context>
    <name>ns::widgets</name>
    <message>
        <source>locked</source>
        <translation>gesperrt</translation>
    </message>
    <message>
        <source>crashed</source>
        <translation>abgestürzt</translation>
    </message>
    <message>
        <source>tumbled</source>
        <translation>umgekippt</translation>
    </message>
    <message>
        <source>armed</source>
        <translation>scharf</translation>
    </message>
    <message>
        <source>flying</source>
        <translation>fliegt</translation>
    </message>
    <message>
        <source>can fly</source>
        <translation>flugbereit</translation>
    </message>
    <message>
        <source>can be armed</source>
        <translation>kann scharf geschaltet werden</translation>
    </message>
    <message>
        <source>not ready</source>
        <translation>nicht bereit</translation>
    </message>
    <message>
        <source>link lost — landing</source>
        <translation>Verbindung verloren — landet</translation>
    </message>
    <message>
        <source>link lost — check power and radio</source>
        <translation>Verbindung verloren — Stromversorgung und Funk prüfen</translation>
    </message>
    <message>
        <source>locked — reboot</source>
        <translation>gesperrt — neu starten</translation>
    </message>
    <message>
        <source>e-stopped — reset before flying</source>
        <translation>Not-Halt ausgelöst — vor dem Flug zurücksetzen</translation>
    </message>
    <message>
        <source>crashed — recover or reboot</source>
        <translation>abgestürzt — wiederherstellen oder neu starten</translation>
    </message>
    <message>
        <source>tumbled — set it upright</source>
        <translation>umgekippt — wieder aufstellen</translation>
    </message>
    <message>
        <source>battery empty — land now</source>
        <translation>Akku leer — sofort landen</translation>
    </message>
    <message>
        <source>battery empty — replace</source>
        <translation>Akku leer — austauschen</translation>
    </message>
    <message>
        <source>mocap lost — landing</source>
        <translation>Mocap verloren — landet</translation>
    </message>
    <message>
        <source>no mocap — check markers and cameras</source>
        <translation>kein Mocap — Marker und Kameras prüfen</translation>
    </message>
    <message>
        <source>battery low — land</source>
        <translation>Akku schwach — landen</translation>
    </message>
    <message>
        <source>battery low — charge</source>
        <translation>Akku schwach — aufladen</translation>
    </message>
    <message>
        <source>weak link — check radio and channel</source>
        <translation>schwache Verbindung — Funk und Kanal prüfen</translation>
    </message>
    <message>
        <source>high latency — fewer vehicles per radio</source>
        <translation>hohe Latenz — weniger Drohnen pro Funkmodul</translation>
    </message>
    <message>
        <source>mocap stale — check cameras</source>
        <translation>Mocap veraltet — Kameras prüfen</translation>
    </message>
    <message>
        <source>connecting…</source>
        <translation>verbindet…</translation>
    </message>
    <message>
        <source>not connected — connect</source>
        <translation>nicht verbunden — verbinden</translation>
    </message>
    <message>
        <source>collision — backing off</source>
        <translation>Kollision — weicht aus</translation>
    </message>
    <message>
        <source>taking off</source>
        <translation>hebt ab</translation>
    </message>
    <message>
        <source>landing</source>
        <translation>landet</translation>
    </message>
    <message>
        <source>no position — check mocap rigid body</source>
        <translation>keine Position — Mocap-Starrkörper prüfen</translation>
    </message>
    <message>
        <source>ready — take off</source>
        <translation>bereit — abheben</translation>
    </message>
</context>
<context>
    <name>ns::widgets::PlotPanel</name>
    <message>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <source>Freeze the plot; samples keep being recorded</source>
        <translation>Friert das Diagramm ein; Messwerte werden weiter aufgezeichnet</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>Leeren</translation>
    </message>
    <message>
        <source>Show only samples that arrive from now on</source>
        <translation>Nur ab jetzt eintreffende Messwerte anzeigen</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>Time window</source>
        <translation>Zeitfenster</translation>
    </message>
    <message>
        <source>Auto y</source>
        <translation>Auto-y</translation>
    </message>
    <message>
        <source>time relative to newest sample [s]</source>
        <translation>Zeit relativ zum neuesten Messwert [s]</translation>
    </message>
</context>
<context>
    <name>ns::widgets::SwarmTableModel</name>
    <message>
        <source>armed</source>
        <translation>scharf</translation>
    </message>
    <message>
        <source>disarmed</source>
        <translation>gesichert</translation>
    </message>
    <message>
        <source>Vehicle</source>
        <translation>Drohne</translation>
    </message>
    <message>
        <source>State</source>
        <translation>Zustand</translation>
    </message>
    <message>
        <source>What to do</source>
        <translation>Was tun</translation>
    </message>
    <message>
        <source>Battery</source>
        <translation>Akku</translation>
    </message>
    <message>
        <source>Link</source>
        <translation>Verbindung</translation>
    </message>
    <message>
        <source>Latency</source>
        <translation>Latenz</translation>
    </message>
    <message>
        <source>Mocap age</source>
        <translation>Mocap-Alter</translation>
    </message>
    <message>
        <source>Armed</source>
        <translation>Scharf</translation>
    </message>
    <message>
        <source>Position</source>
        <translation>Position</translation>
    </message>
</context>
<context>
    <name>nsui::MainWindow</name>
    <message>
        <source>Go-to</source>
        <translation>Anflug</translation>
    </message>
    <message>
        <source>Actions</source>
        <translation>Aktionen</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>Verbinden</translation>
    </message>
    <message>
        <source>Take off</source>
        <translation>Abheben</translation>
    </message>
    <message>
        <source>Land</source>
        <translation>Landen</translation>
    </message>
    <message>
        <source>Go to…</source>
        <translation>Anfliegen…</translation>
    </message>
    <message>
        <source>Grid</source>
        <translation>Raster</translation>
    </message>
    <message>
        <source>Circle</source>
        <translation>Kreis</translation>
    </message>
    <message>
        <source>◀ Prev</source>
        <translation>◀ Vorh.</translation>
    </message>
    <message>
        <source>Next ▶</source>
        <translation>Nächste ▶</translation>
    </message>
    <message>
        <source>All</source>
        <translation>Alle</translation>
    </message>
    <message>
        <source>E-STOP  (Space / Esc)</source>
        <translation>E-STOP  (Leertaste / Esc)</translation>
    </message>
    <message>
        <source>&amp;Swarm</source>
        <translation>&amp;Schwarm</translation>
    </message>
    <message>
        <source>E-STOP all</source>
        <translation>E-STOP für alle</translation>
    </message>
    <message>
        <source>Quit</source>
        <translation>Beenden</translation>
    </message>
    <message>
        <source>&amp;Plots</source>
        <translation>Dia&amp;gramme</translation>
    </message>
    <message>
        <source>mocap %1 Hz (expected ≥ 50)</source>
        <translation>Mocap %1 Hz (erwartet ≥ 50)</translation>
    </message>
    <message>
        <source>%1 link lost</source>
        <translation>%1: Verbindung verloren</translation>
    </message>
    <message>
        <source>%1 latency %2 ms</source>
        <translation>%1: Latenz %2 ms</translation>
    </message>
    <message>
        <source>%1 ack rate %2 %</source>
        <translation>%1: Bestätigungsrate %2 %</translation>
    </message>
    <message>
        <source>%1 mocap %2 ms old</source>
        <translation>%1: Mocap %2 ms alt</translation>
    </message>
    <message>
        <source>⚠ Link health: </source>
        <translation>⚠ Verbindungszustand: </translation>
    </message>
    <message>
        <source>mocap %1 Hz · worst link %2 %</source>
        <translation>Mocap %1 Hz · schlechteste Verbindung %2 %</translation>
    </message>
    <message>
        <source>Target: all vehicles</source>
        <translation>Ziel: alle Drohnen</translation>
    </message>
    <message>
        <source>Target: %1</source>
        <translation>Ziel: %1</translation>
    </message>
    <message>
        <source>nanoswarm — %1</source>
        <translation>nanoswarm — %1</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation>&amp;Werkzeuge</translation>
    </message>
    <message>
        <source>E-STOP all (Space / Esc)</source>
        <translation>E-STOP für alle (Leertaste / Esc)</translation>
    </message>
    <message>
        <source>: done</source>
        <translation>: erledigt</translation>
    </message>
    <message>
        <source>select one vehicle (N / P) for a go-to</source>
        <translation>für einen Anflug eine Drohne auswählen (N / P)</translation>
    </message>
    <message>
        <source>Go to — %1</source>
        <translation>Anflug — %1</translation>
    </message>
    <message>
        <source>x (m)</source>
        <translation>x (m)</translation>
    </message>
    <message>
        <source>y (m)</source>
        <translation>y (m)</translation>
    </message>
    <message>
        <source>z (m)</source>
        <translation>z (m)</translation>
    </message>
</context>
<context>
    <name>station::AxisMonitorModel</name>
    <message>
        <source>no gamepad</source>
        <translation>kein Gamepad</translation>
    </message>
    <message>
        <source>%1 °/s</source>
        <translation>%1 °/s</translation>
    </message>
    <message>
        <source>%1 m/s</source>
        <translation>%1 m/s</translation>
    </message>
    <message>
        <source>device axis</source>
        <translation>Geräteachse</translation>
    </message>
    <message>
        <source>Axis</source>
        <translation>Achse</translation>
    </message>
    <message>
        <source>Input</source>
        <translation>Eingang</translation>
    </message>
    <message>
        <source>Raw</source>
        <translation>Roh</translation>
    </message>
    <message>
        <source>Shaped</source>
        <translation>Geformt</translation>
    </message>
    <message>
        <source>Command</source>
        <translation>Befehl</translation>
    </message>
</context>
<context>
    <name>station::MappingEditorModel</name>
    <message>
        <source>cancelled</source>
        <translation>abgebrochen</translation>
    </message>
    <message>
        <source>%1 is the e-stop input; pick another for %2</source>
        <translation>%1 ist der E-STOP-Eingang; für %2 einen anderen wählen</translation>
    </message>
    <message>
        <source>%1 → %2</source>
        <translation>%1 → %2</translation>
    </message>
    <message>
        <source>; now unbound: %1</source>
        <translation>; jetzt nicht belegt: %1</translation>
    </message>
    <message>
        <source>the e-stop must stay bound; bind it to another input instead</source>
        <translation>der E-STOP muss belegt bleiben; stattdessen auf einen anderen Eingang legen</translation>
    </message>
    <message>
        <source>%1 and %2 share %3</source>
        <translation>%1 und %2 teilen sich %3</translation>
    </message>
    <message>
        <source>move the stick the positive way…</source>
        <translation>Stick in positive Richtung bewegen…</translation>
    </message>
    <message>
        <source>press a button…</source>
        <translation>Taste drücken…</translation>
    </message>
    <message>
        <source>Action</source>
        <translation>Aktion</translation>
    </message>
    <message>
        <source>Input</source>
        <translation>Eingang</translation>
    </message>
    <message>
        <source>Invert</source>
        <translation>Invertieren</translation>
    </message>
    <message>
        <source>Deadband</source>
        <translation>Totzone</translation>
    </message>
    <message>
        <source>Expo</source>
        <translation>Expo</translation>
    </message>
</context>
</TS>
