<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de" sourcelanguage="en">
<context>
    <name>QObject</name>
    <message>
        <source>Parameters</source>
        <translation>Parameter</translation>
    </message>
    <message>
        <source>Tuning</source>
        <translation>Abstimmung</translation>
    </message>
</context>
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
    <message>
        <source>Motive PC&apos;s IPv4 address (with --roster; default the roster&apos;s motion_capture.hostname, else 127.0.0.1).</source>
        <translation>IPv4-Adresse des Motive-PCs (mit --roster; Standard: motion_capture.hostname der Schwarmdatei, sonst 127.0.0.1).</translation>
    </message>
    <message>
        <source>This machine&apos;s IPv4 address on the mocap network.</source>
        <translation>IPv4-Adresse dieses Rechners im Mocap-Netz.</translation>
    </message>
    <message>
        <source>Motive streams unicast (default: multicast).</source>
        <translation>Motive sendet per Unicast (Standard: Multicast).</translation>
    </message>
    <message>
        <source>Motive&apos;s streaming Up Axis: y or z (default z).</source>
        <translation>Up Axis des Motive-Streamings: y oder z (Standard: z).</translation>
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
        <source>link lost — landing; press C to reconnect</source>
        <translation>Verbindung verloren — landet; C drücken zum Neuverbinden</translation>
    </message>
    <message>
        <source>link lost — check power and radio, press C</source>
        <translation>Verbindung verloren — Stromversorgung und Funk prüfen, C drücken</translation>
    </message>
    <message>
        <source>locked — reboot (R)</source>
        <translation>gesperrt — neu starten (R)</translation>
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
    <message>
        <source>Attitude, torque, disturbance</source>
        <translation>Lage, Moment, Störung</translation>
    </message>
    <message>
        <source>Position</source>
        <translation>Position</translation>
    </message>
    <message>
        <source>Force and force disturbance</source>
        <translation>Kraft und Kraftstörung</translation>
    </message>
    <message>
        <source>x-y track</source>
        <translation>x-y-Bahn</translation>
    </message>
    <message>
        <source>Plot</source>
        <translation>Diagramm</translation>
    </message>
    <message>
        <source>attitude</source>
        <translation>Lage</translation>
    </message>
    <message>
        <source>torque</source>
        <translation>Moment</translation>
    </message>
    <message>
        <source>position</source>
        <translation>Position</translation>
    </message>
    <message>
        <source>force</source>
        <translation>Kraft</translation>
    </message>
    <message>
        <source>Idle</source>
        <translation>Leerlauf</translation>
    </message>
    <message>
        <source>TakingOff</source>
        <translation>Hebt ab</translation>
    </message>
    <message>
        <source>Flying</source>
        <translation>Fliegt</translation>
    </message>
    <message>
        <source>CollisionReaction</source>
        <translation>Kollisionsreaktion</translation>
    </message>
    <message>
        <source>Landing</source>
        <translation>Landet</translation>
    </message>
    <message>
        <source>Landed</source>
        <translation>Gelandet</translation>
    </message>
    <message>
        <source>Emergency</source>
        <translation>Notfall</translation>
    </message>
    <message>
        <source>?</source>
        <translation>?</translation>
    </message>
    <message>
        <source>on the ground</source>
        <translation>am Boden</translation>
    </message>
    <message>
        <source>hovering</source>
        <translation>schwebt</translation>
    </message>
    <message>
        <source>moving</source>
        <translation>bewegt sich</translation>
    </message>
    <message>
        <source>touching down</source>
        <translation>setzt auf</translation>
    </message>
    <message>
        <source>manual</source>
        <translation>manuell</translation>
    </message>
    <message>
        <source>e-stopped</source>
        <translation>Not-Halt</translation>
    </message>
    <message>
        <source>link lost</source>
        <translation>Verbindung verloren</translation>
    </message>
    <message>
        <source>station: %1</source>
        <translation>Station: %1</translation>
    </message>
    <message>
        <source>connect failed — %1; press C to retry</source>
        <translation>Verbinden fehlgeschlagen — %1; C drücken für neuen Versuch</translation>
    </message>
    <message>
        <source>no setpoints — landing on its own</source>
        <translation>keine Sollwerte — landet selbstständig</translation>
    </message>
    <message>
        <source>no setpoints — holding, then landing</source>
        <translation>keine Sollwerte — hält die Position, landet dann</translation>
    </message>
    <message>
        <source>connecting: %1</source>
        <translation>verbindet: %1</translation>
    </message>
    <message>
        <source>manual — flown by the gamepad</source>
        <translation>manuell — vom Gamepad geflogen</translation>
    </message>
    <message>
        <source>flying on its own — land or e-stop</source>
        <translation>fliegt selbstständig — landen oder E-STOP</translation>
    </message>
    <message>
        <source>no reports for %1 s — press C to reconnect</source>
        <translation>seit %1 s keine Meldungen — C drücken zum Neuverbinden</translation>
    </message>
    <message>
        <source>e-stopped — reboot (R) to fly again</source>
        <translation>not-gestoppt — neu starten (R), um wieder zu fliegen</translation>
    </message>
    <message>
        <source>rebooting…</source>
        <translation>startet neu…</translation>
    </message>
</context>
<context>
    <name>ns::widgets::AxisMonitorView</name>
    <message>
        <source>no gamepad</source>
        <translation>kein Gamepad</translation>
    </message>
    <message>
        <source>Buttons (bold: bound to an action)</source>
        <translation>Tasten (fett: einer Aktion zugeordnet)</translation>
    </message>
</context>
<context>
    <name>ns::widgets::ButtonLights</name>
    <message>
        <source>%1: not bound</source>
        <translation>%1: nicht belegt</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
</context>
<context>
    <name>ns::widgets::CalibrationWizard</name>
    <message>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <source>Align the motion-capture frame to gravity. Place the vehicles on the floor, still. The wizard records their accelerometers, takes them off, turns them half a turn, lands them and records again: the two headings separate the frame&apos;s tilt from each vehicle&apos;s own offsets.</source>
        <translation>Das Motion-Capture-Koordinatensystem an der Schwerkraft ausrichten. Die Drohnen ruhig auf den Boden stellen. Der Assistent zeichnet ihre Beschleunigungssensoren auf, lässt sie abheben, dreht sie um eine halbe Umdrehung, landet sie und zeichnet erneut auf: die zwei Ausrichtungen trennen die Neigung des Systems von den eigenen Offsets jeder Drohne.</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Starten</translation>
    </message>
    <message>
        <source>Vehicle</source>
        <translation>Drohne</translation>
    </message>
    <message>
        <source>q_bm</source>
        <translation>q_bm</translation>
    </message>
    <message>
        <source>Change</source>
        <translation>Änderung</translation>
    </message>
    <message>
        <source>Residual</source>
        <translation>Residuum</translation>
    </message>
    <message>
        <source>Confidence (1σ)</source>
        <translation>Konfidenz (1σ)</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <source>Accept</source>
        <translation>Übernehmen</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Schließen</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>No vehicle selected: select the vehicles to calibrate in the swarm table.</source>
        <translation>Keine Drohne ausgewählt: die zu kalibrierenden Drohnen in der Schwarmtabelle auswählen.</translation>
    </message>
    <message>
        <source>Vehicles: %1</source>
        <translation>Drohnen: %1</translation>
    </message>
    <message>
        <source>Starting the IMU telemetry…</source>
        <translation>IMU-Telemetrie wird gestartet…</translation>
    </message>
    <message>
        <source>Recording the vehicles standing still — do not touch them.</source>
        <translation>Die Drohnen werden im Stillstand aufgezeichnet — nicht berühren.</translation>
    </message>
    <message>
        <source>Taking off.</source>
        <translation>Abheben.</translation>
    </message>
    <message>
        <source>Landing.</source>
        <translation>Landung.</translation>
    </message>
    <message>
        <source>Waiting for the vehicles to settle.</source>
        <translation>Warten, bis die Drohnen zur Ruhe kommen.</translation>
    </message>
    <message>
        <source>Recording them still at the new heading — do not touch them.</source>
        <translation>Aufzeichnung im Stillstand in der neuen Ausrichtung — nicht berühren.</translation>
    </message>
    <message>
        <source>Live residual: %1</source>
        <translation>Aktuelles Residuum: %1</translation>
    </message>
    <message>
        <source>Live residual: —</source>
        <translation>Aktuelles Residuum: —</translation>
    </message>
    <message>
        <source>%1 IMU samples, %2 mocap frames</source>
        <translation>%1 IMU-Messwerte, %2 Mocap-Frames</translation>
    </message>
    <message>
        <source>OK</source>
        <translation>OK</translation>
    </message>
    <message>
        <source>Not usable: %1</source>
        <translation>Nicht verwendbar: %1</translation>
    </message>
    <message>
        <source>The mocap frame was not estimated.</source>
        <translation>Das Mocap-Koordinatensystem wurde nicht geschätzt.</translation>
    </message>
    <message>
        <source>Mocap frame tilt against gravity: %1 ± %2 (observability %3 %, residual %4).</source>
        <translation>Neigung des Mocap-Systems gegen die Schwerkraft: %1 ± %2 (Beobachtbarkeit %3 %, Residuum %4).</translation>
    </message>
    <message>
        <source>The calibration stopped: %1</source>
        <translation>Die Kalibrierung wurde gestoppt: %1</translation>
    </message>
    <message>
        <source>Calibration applied.</source>
        <translation>Kalibrierung übernommen.</translation>
    </message>
    <message>
        <source>Calibration applied. %1</source>
        <translation>Kalibrierung übernommen. %1</translation>
    </message>
    <message>
        <source>Applying the calibration failed: %1</source>
        <translation>Übernehmen der Kalibrierung fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>Marker calibration (q_bm). Place each vehicle level on the floor, at least 1 m from obstacles, with room for 0.5 m moves in x and y. The wizard records the vehicles standing still, takes them off, rocks them briskly back and forth (tilting them about 15°) and turns them for about half a minute, lands them facing the other way and records them still again. Keep the area clear; Cancel lands them at any time.</source>
        <translation>Markerkalibrierung (q_bm). Jede Drohne waagerecht auf den Boden stellen, mindestens 1 m von Hindernissen entfernt, mit Platz für 0.5 m Bewegung in x und y. Der Assistent zeichnet die Drohnen im Stillstand auf, lässt sie abheben, schaukelt sie zügig hin und her (Neigung etwa 15°) und dreht sie etwa eine halbe Minute lang, landet sie mit umgekehrter Ausrichtung und zeichnet sie erneut im Stillstand auf. Den Bereich frei halten; Abbrechen landet sie jederzeit.</translation>
    </message>
    <message>
        <source>Rocking and turning the vehicles.</source>
        <translation>Die Drohnen werden geschaukelt und gedreht.</translation>
    </message>
</context>
<context>
    <name>ns::widgets::ChannelTree</name>
    <message>
        <source>Filter channels</source>
        <translation>Kanäle filtern</translation>
    </message>
    <message>
        <source>Channel</source>
        <translation>Kanal</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Einheit</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>Art</translation>
    </message>
    <message>
        <source>vehicle %1</source>
        <translation>Drohne %1</translation>
    </message>
</context>
<context>
    <name>ns::widgets::LogPlotPanel</name>
    <message>
        <source>time [s]</source>
        <translation>Zeit [s]</translation>
    </message>
    <message>
        <source>Series</source>
        <translation>Reihe</translation>
    </message>
    <message>
        <source>At cursor</source>
        <translation>Am Cursor</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Einheit</translation>
    </message>
    <message>
        <source>Scale</source>
        <translation>Skalierung</translation>
    </message>
    <message>
        <source>Offset</source>
        <translation>Versatz</translation>
    </message>
</context>
<context>
    <name>ns::widgets::LogStatsView</name>
    <message>
        <source>Series</source>
        <translation>Reihe</translation>
    </message>
    <message>
        <source>n</source>
        <translation>n</translation>
    </message>
    <message>
        <source>Mean</source>
        <translation>Mittelwert</translation>
    </message>
    <message>
        <source>Min</source>
        <translation>Min</translation>
    </message>
    <message>
        <source>Max</source>
        <translation>Max</translation>
    </message>
    <message>
        <source>Trace A</source>
        <translation>Verlauf A</translation>
    </message>
    <message>
        <source>Trace B</source>
        <translation>Verlauf B</translation>
    </message>
    <message>
        <source>RMSE (A − B)</source>
        <translation>RMSE (A − B)</translation>
    </message>
    <message>
        <source>%1 s … %2 s</source>
        <translation>%1 s … %2 s</translation>
    </message>
    <message>
        <source>%1 (%2 pairs)</source>
        <translation>%1 (%2 Paare)</translation>
    </message>
    <message>
        <source>— (the traces do not overlap)</source>
        <translation>— (die Verläufe überlappen nicht)</translation>
    </message>
    <message>
        <source>Statistics follow the visible range.</source>
        <translation>Die Statistik folgt dem sichtbaren Bereich.</translation>
    </message>
    <message>
        <source>%1 s … %2 s (updating…)</source>
        <translation>%1 s … %2 s (wird aktualisiert…)</translation>
    </message>
    <message>
        <source>Updating…</source>
        <translation>Wird aktualisiert…</translation>
    </message>
</context>
<context>
    <name>ns::widgets::LogViewerWidget</name>
    <message>
        <source>Not in this recording: %1</source>
        <translation>Nicht in dieser Aufzeichnung: %1</translation>
    </message>
</context>
<context>
    <name>ns::widgets::LogXYPanel</name>
    <message>
        <source>x [m]</source>
        <translation>x [m]</translation>
    </message>
    <message>
        <source>y [m]</source>
        <translation>y [m]</translation>
    </message>
</context>
<context>
    <name>ns::widgets::ManualStatusStrip</name>
    <message>
        <source>Gamepad flies</source>
        <translation>Gamepad fliegt</translation>
    </message>
    <message>
        <source>Gamepad target vehicle</source>
        <translation>Vom Gamepad gesteuerte Drohne</translation>
    </message>
    <message>
        <source>manual off</source>
        <translation>Handsteuerung aus</translation>
    </message>
    <message>
        <source>no vehicle</source>
        <translation>keine Drohne</translation>
    </message>
</context>
<context>
    <name>ns::widgets::MappingEditorView</name>
    <message>
        <source>Bind…</source>
        <translation>Belegen…</translation>
    </message>
    <message>
        <source>Then press a button or move an axis on the gamepad</source>
        <translation>Dann eine Taste drücken oder eine Achse am Gamepad bewegen</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>Belegung entfernen</translation>
    </message>
    <message>
        <source>Defaults</source>
        <translation>Standardwerte</translation>
    </message>
    <message>
        <source>Reload</source>
        <translation>Neu laden</translation>
    </message>
    <message>
        <source>Save</source>
        <translation>Speichern</translation>
    </message>
    <message>
        <source>Select an action first, then Bind.</source>
        <translation>Zuerst eine Aktion wählen, dann Belegen.</translation>
    </message>
    <message>
        <source>Press a button or move an axis on the gamepad for “%1”… (Cancel stops; the e-stop button stays the e-stop)</source>
        <translation>Für „%1“ eine Taste drücken oder eine Achse am Gamepad bewegen… (Abbrechen beendet; die E-STOP-Taste bleibt der E-STOP)</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
</context>
<context>
    <name>ns::widgets::ParamBrowser</name>
    <message>
        <source>Read all</source>
        <translation>Alle lesen</translation>
    </message>
    <message>
        <source>Filter (e.g. posCtl or kp)</source>
        <translation>Filter (z. B. posCtl oder kp)</translation>
    </message>
    <message>
        <source>Read every parameter from the vehicle</source>
        <translation>Alle Parameter von der Drohne lesen</translation>
    </message>
    <message>
        <source>No vehicle</source>
        <translation>Keine Drohne</translation>
    </message>
</context>
<context>
    <name>ns::widgets::ParamTreeModel</name>
    <message>
        <source>read-only</source>
        <translation>schreibgeschützt</translation>
    </message>
    <message>
        <source>read/write</source>
        <translation>lesen/schreiben</translation>
    </message>
    <message>
        <source>%1 (%2%3), limits %4 … %5%6</source>
        <translation>%1 (%2%3), Grenzen %4 … %5%6</translation>
    </message>
    <message>
        <source>, read-only</source>
        <translation>, schreibgeschützt</translation>
    </message>
    <message>
        <source>%1 is read-only</source>
        <translation>%1 ist schreibgeschützt</translation>
    </message>
    <message>
        <source>%1: not a number</source>
        <translation>%1: keine Zahl</translation>
    </message>
    <message>
        <source>%1 takes whole numbers only</source>
        <translation>%1 nimmt nur ganze Zahlen an</translation>
    </message>
    <message>
        <source>%1: %2 is outside %3 … %4</source>
        <translation>%1: %2 liegt außerhalb von %3 … %4</translation>
    </message>
    <message>
        <source>Parameter</source>
        <translation>Parameter</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Wert</translation>
    </message>
    <message>
        <source>Default</source>
        <translation>Standard</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Einheit</translation>
    </message>
    <message>
        <source>Type</source>
        <translation>Typ</translation>
    </message>
    <message>
        <source>Access</source>
        <translation>Zugriff</translation>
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
    <name>ns::widgets::StepPlot</name>
    <message>
        <source>Run a step test to see the response</source>
        <translation>Sprungtest starten, um die Antwort zu sehen</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
</context>
<context>
    <name>ns::widgets::StepTestPage</name>
    <message>
        <source>Run step test</source>
        <translation>Sprungtest starten</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>x</source>
        <translation>x</translation>
    </message>
    <message>
        <source>y</source>
        <translation>y</translation>
    </message>
    <message>
        <source>z</source>
        <translation>z</translation>
    </message>
    <message>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>How long the stepped setpoint is held, and then the original one</source>
        <translation>Wie lange der gesprungene Sollwert gehalten wird, danach der ursprüngliche</translation>
    </message>
    <message>
        <source>Step the hovering vehicle&apos;s setpoint on the axis, hold, and step back</source>
        <translation>Sollwert der schwebenden Drohne auf der Achse springen lassen, halten und zurückspringen</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>Sprung</translation>
    </message>
    <message>
        <source>Step back</source>
        <translation>Rücksprung</translation>
    </message>
    <message>
        <source>Rise time 10–90 %</source>
        <translation>Anstiegszeit 10–90 %</translation>
    </message>
    <message>
        <source>Overshoot</source>
        <translation>Überschwingen</translation>
    </message>
    <message>
        <source>Settling time</source>
        <translation>Einschwingzeit</translation>
    </message>
    <message>
        <source>RMSE</source>
        <translation>RMSE</translation>
    </message>
    <message>
        <source>Axis</source>
        <translation>Achse</translation>
    </message>
    <message>
        <source>Amplitude</source>
        <translation>Amplitude</translation>
    </message>
    <message>
        <source>Hold</source>
        <translation>Haltezeit</translation>
    </message>
    <message>
        <source>Step test on %1 running…</source>
        <translation>Sprungtest an %1 läuft…</translation>
    </message>
    <message>
        <source>Select one flying vehicle.</source>
        <translation>Eine fliegende Drohne auswählen.</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>not reached</source>
        <translation>nicht erreicht</translation>
    </message>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>%1 s (±%2 cm)</source>
        <translation>%1 s (±%2 cm)</translation>
    </message>
    <message>
        <source>not settled (±%1 cm)</source>
        <translation>nicht eingeschwungen (±%1 cm)</translation>
    </message>
    <message>
        <source>%1 cm</source>
        <translation>%1 cm</translation>
    </message>
    <message>
        <source>%1: %2 m step on %3 done.</source>
        <translation>%1: Sprung um %2 m auf %3 erledigt.</translation>
    </message>
    <message>
        <source>%1: step test: %2</source>
        <translation>%1: Sprungtest: %2</translation>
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
    <message>
        <source>disconnected</source>
        <translation>getrennt</translation>
    </message>
    <message>
        <source>connecting</source>
        <translation>verbindet</translation>
    </message>
    <message>
        <source>connected</source>
        <translation>verbunden</translation>
    </message>
    <message>
        <source>lost</source>
        <translation>verloren</translation>
    </message>
</context>
<context>
    <name>ns::widgets::TuningPanel</name>
    <message>
        <source>Attitude</source>
        <translation>Lage</translation>
    </message>
    <message>
        <source>K_p</source>
        <translation>K_p</translation>
    </message>
    <message>
        <source>Attitude stiffness (eq. 10)</source>
        <translation>Lagesteifigkeit (Gl. 10)</translation>
    </message>
    <message>
        <source>K_d</source>
        <translation>K_d</translation>
    </message>
    <message>
        <source>Attitude damping (eq. 10)</source>
        <translation>Lagedämpfung (Gl. 10)</translation>
    </message>
    <message>
        <source>K_DO,a</source>
        <translation>K_DO,a</translation>
    </message>
    <message>
        <source>Torque observer gain (eq. 11–12)</source>
        <translation>Verstärkung des Momentenbeobachters (Gl. 11–12)</translation>
    </message>
    <message>
        <source>Prefilter ω²</source>
        <translation>Vorfilter ω²</translation>
    </message>
    <message>
        <source>Quaternion prefilter stiffness, α of eq. 7–9</source>
        <translation>Steifigkeit des Quaternion-Vorfilters, α aus Gl. 7–9</translation>
    </message>
    <message>
        <source>Prefilter 2ζω</source>
        <translation>Vorfilter 2ζω</translation>
    </message>
    <message>
        <source>Quaternion prefilter damping, α of eq. 7–9</source>
        <translation>Dämpfung des Quaternion-Vorfilters, α aus Gl. 7–9</translation>
    </message>
    <message>
        <source>Position</source>
        <translation>Position</translation>
    </message>
    <message>
        <source>Position stiffness (eq. 19)</source>
        <translation>Positionssteifigkeit (Gl. 19)</translation>
    </message>
    <message>
        <source>Position damping (eq. 19)</source>
        <translation>Positionsdämpfung (Gl. 19)</translation>
    </message>
    <message>
        <source>K_DO,p</source>
        <translation>K_DO,p</translation>
    </message>
    <message>
        <source>Force observer gain (eq. 22–24)</source>
        <translation>Verstärkung des Kraftbeobachters (Gl. 22–24)</translation>
    </message>
    <message>
        <source>Λ setpoint</source>
        <translation>Λ Sollwert</translation>
    </message>
    <message>
        <source>Third-order setpoint filter (eq. 18)</source>
        <translation>Sollwertfilter 3. Ordnung (Gl. 18)</translation>
    </message>
    <message>
        <source>Λ measurement</source>
        <translation>Λ Messung</translation>
    </message>
    <message>
        <source>Third-order measurement filter (eq. 18)</source>
        <translation>Messfilter 3. Ordnung (Gl. 18)</translation>
    </message>
    <message>
        <source>Detection</source>
        <translation>Erkennung</translation>
    </message>
    <message>
        <source>Landing threshold</source>
        <translation>Landeschwelle</translation>
    </message>
    <message>
        <source>Landing detector force threshold</source>
        <translation>Kraftschwelle der Landeerkennung</translation>
    </message>
    <message>
        <source>Collision threshold</source>
        <translation>Kollisionsschwelle</translation>
    </message>
    <message>
        <source>Collision detector force threshold (eq. 28–31)</source>
        <translation>Kraftschwelle der Kollisionserkennung (Gl. 28–31)</translation>
    </message>
    <message>
        <source>Vehicle</source>
        <translation>Drohne</translation>
    </message>
    <message>
        <source>Nominal mass</source>
        <translation>Nennmasse</translation>
    </message>
    <message>
        <source>Nominal mass m</source>
        <translation>Nennmasse m</translation>
    </message>
    <message>
        <source>Apply</source>
        <translation>Anwenden</translation>
    </message>
    <message>
        <source>Revert</source>
        <translation>Zurücksetzen</translation>
    </message>
    <message>
        <source>This vehicle</source>
        <translation>Diese Drohne</translation>
    </message>
    <message>
        <source>Selection</source>
        <translation>Auswahl</translation>
    </message>
    <message>
        <source>All vehicles</source>
        <translation>Alle Drohnen</translation>
    </message>
    <message>
        <source>Save profile…</source>
        <translation>Profil speichern…</translation>
    </message>
    <message>
        <source>Load profile…</source>
        <translation>Profil laden…</translation>
    </message>
    <message>
        <source>Write the edited gains</source>
        <translation>Die geänderten Verstärkungen schreiben</translation>
    </message>
    <message>
        <source>Back to the values from before the edits</source>
        <translation>Zurück zu den Werten vor den Änderungen</translation>
    </message>
    <message>
        <source>Apply to</source>
        <translation>Anwenden auf</translation>
    </message>
    <message>
        <source>No vehicle selected</source>
        <translation>Keine Drohne ausgewählt</translation>
    </message>
    <message>
        <source>Gains of %1</source>
        <translation>Verstärkungen von %1</translation>
    </message>
    <message>
        <source>Nothing to apply: no gain differs from the vehicle&apos;s.</source>
        <translation>Nichts anzuwenden: keine Verstärkung weicht von der Drohne ab.</translation>
    </message>
    <message numerus="yes">
        <source>Writing %n gain(s)…</source>
        <translation>
            <numerusform>%n Verstärkung wird geschrieben…</numerusform>
            <numerusform>%n Verstärkungen werden geschrieben…</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Writing back %n gain(s) from before the edits…</source>
        <translation>
            <numerusform>%n Verstärkung von vor den Änderungen wird zurückgeschrieben…</numerusform>
            <numerusform>%n Verstärkungen von vor den Änderungen werden zurückgeschrieben…</numerusform>
        </translation>
    </message>
    <message>
        <source>Edits discarded.</source>
        <translation>Änderungen verworfen.</translation>
    </message>
</context>
<context>
    <name>ns::ui</name>
    <message>
        <source>Draw a figure of the flight log LOGFILE without a window and exit.</source>
        <translation>Eine Abbildung des Fluglogs LOGFILE ohne Fenster zeichnen und beenden.</translation>
    </message>
    <message>
        <source>Figure preset: %1.</source>
        <translation>Abbildungsvorlage: %1.</translation>
    </message>
    <message>
        <source>PNG file the figure goes to.</source>
        <translation>PNG-Datei, in die die Abbildung geschrieben wird.</translation>
    </message>
    <message>
        <source>Figure size in pixels (default 1200x800).</source>
        <translation>Größe der Abbildung in Pixeln (Standard: 1200x800).</translation>
    </message>
    <message>
        <source>Vehicle ids for the figure, comma separated (default: the first).</source>
        <translation>Drohnen-IDs für die Abbildung, durch Kommas getrennt (Standard: die erste).</translation>
    </message>
    <message>
        <source>A flight log (.nslog) to open in the log viewer.</source>
        <translation>Ein Fluglog (.nslog), das im Log-Betrachter geöffnet wird.</translation>
    </message>
    <message>
        <source>Unknown preset &apos;%1&apos; (%2).</source>
        <translation>Unbekannte Vorlage „%1“ (%2).</translation>
    </message>
    <message>
        <source>&apos;%1&apos; has no vehicles to plot.</source>
        <translation>„%1“ enthält keine Drohnen zum Zeichnen.</translation>
    </message>
    <message>
        <source>&apos;%1&apos; has none of the channels of the %2 preset (%3).</source>
        <translation>„%1“ hat keinen der Kanäle der Vorlage %2 (%3).</translation>
    </message>
    <message>
        <source>--render needs --out FIG.png</source>
        <translation>--render braucht --out FIG.png</translation>
    </message>
    <message>
        <source>--size wants WxH, e.g. 1200x800, got &apos;%1&apos;</source>
        <translation>--size erwartet BxH, z. B. 1200x800, erhalten: „%1“</translation>
    </message>
    <message>
        <source>--vehicles wants ids like 0,1, got &apos;%1&apos;</source>
        <translation>--vehicles erwartet IDs wie 0,1, erhalten: „%1“</translation>
    </message>
    <message>
        <source>cannot write %1</source>
        <translation>%1 lässt sich nicht schreiben</translation>
    </message>
    <message>
        <source>figure %1 written</source>
        <translation>Abbildung %1 geschrieben</translation>
    </message>
    <message>
        <source>Vehicle name for the figure, e.g. cf1 (repeat it or separate names by commas).</source>
        <translation>Fahrzeugname für die Abbildung, z. B. cf1 (wiederholen oder Namen durch Kommas trennen).</translation>
    </message>
    <message>
        <source>Start of the figure&apos;s time window in seconds of the log&apos;s time axis (default: the start of the recording).</source>
        <translation>Beginn des Zeitfensters der Abbildung in Sekunden der Zeitachse des Logs (Standard: Beginn der Aufzeichnung).</translation>
    </message>
    <message>
        <source>End of the figure&apos;s time window in seconds (default: the end of the recording).</source>
        <translation>Ende des Zeitfensters der Abbildung in Sekunden (Standard: Ende der Aufzeichnung).</translation>
    </message>
    <message>
        <source>--%1 wants a time in seconds, e.g. 12.5, got &apos;%2&apos;</source>
        <translation>--%1 erwartet eine Zeit in Sekunden, z. B. 12.5, erhalten: &apos;%2&apos;</translation>
    </message>
    <message>
        <source>&apos;%1&apos; has no vehicle named &apos;%2&apos; (it has: %3).</source>
        <translation>&apos;%1&apos; hat kein Fahrzeug namens &apos;%2&apos; (vorhanden: %3).</translation>
    </message>
    <message>
        <source>The time window must end after it starts (--from %1 s, --to %2 s).</source>
        <translation>Das Zeitfenster muss nach seinem Beginn enden (--from %1 s, --to %2 s).</translation>
    </message>
    <message>
        <source>The time window %1 s … %2 s is not inside the recording (%3 s … %4 s).</source>
        <translation>Das Zeitfenster %1 s … %2 s liegt nicht innerhalb der Aufzeichnung (%3 s … %4 s).</translation>
    </message>
    <message>
        <source>The time window must be at least 1 ms long.</source>
        <translation>Das Zeitfenster muss mindestens 1 ms lang sein.</translation>
    </message>
    <message>
        <source>&apos;%1&apos; has no samples of the %2 preset between %3 s and %4 s: no figure.</source>
        <translation>„%1“ enthält zwischen %3 s und %4 s keine Werte der Vorlage %2: keine Abbildung.</translation>
    </message>
</context>
<context>
    <name>ns::ui::Calibration</name>
    <message>
        <source>Marker calibration (q_bm)…</source>
        <translation>Markerkalibrierung (q_bm)…</translation>
    </message>
    <message>
        <source>Marker calibration</source>
        <translation>Markerkalibrierung</translation>
    </message>
    <message>
        <source>Align mocap frame to gravity…</source>
        <translation>Mocap-System an der Schwerkraft ausrichten…</translation>
    </message>
    <message>
        <source>Mocap frame alignment</source>
        <translation>Ausrichtung des Mocap-Systems</translation>
    </message>
</context>
<context>
    <name>ns::ui::CalibrationController</name>
    <message>
        <source>cancelled by the operator</source>
        <translation>vom Bediener abgebrochen</translation>
    </message>
    <message>
        <source>The roster in memory is updated (no roster file to save to).</source>
        <translation>Die Schwarmliste im Speicher ist aktualisiert (keine Datei zum Speichern).</translation>
    </message>
</context>
<context>
    <name>ns::ui::GamepadDock</name>
    <message>
        <source>Gamepad</source>
        <translation>Gamepad</translation>
    </message>
</context>
<context>
    <name>ns::ui::GamepadPanel</name>
    <message>
        <source>Gamepads unavailable (SDL: %1). The rest of the station works.</source>
        <translation>Gamepads nicht verfügbar (SDL: %1). Der Rest der Station funktioniert.</translation>
    </message>
    <message>
        <source>%1: %2 — using the default mapping</source>
        <translation>%1: %2 — Standardbelegung wird verwendet</translation>
    </message>
    <message>
        <source>Plugged-in gamepads; the chosen one flies</source>
        <translation>Angeschlossene Gamepads; das gewählte fliegt</translation>
    </message>
    <message>
        <source>Gamepad</source>
        <translation>Gamepad</translation>
    </message>
    <message>
        <source>Fly this vehicle</source>
        <translation>Diese Drohne fliegen</translation>
    </message>
    <message>
        <source>Make the chosen vehicle the gamepad&apos;s target (stop manual mode on the current one first)</source>
        <translation>Die gewählte Drohne zum Ziel des Gamepads machen (zuerst die Handsteuerung der aktuellen beenden)</translation>
    </message>
    <message>
        <source>Vehicle</source>
        <translation>Drohne</translation>
    </message>
    <message>
        <source>Start manual</source>
        <translation>Handsteuerung starten</translation>
    </message>
    <message>
        <source>Stop manual</source>
        <translation>Handsteuerung beenden</translation>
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
        <source>Sticks</source>
        <translation>Sticks</translation>
    </message>
    <message>
        <source> m/s</source>
        <translation> m/s</translation>
    </message>
    <message>
        <source>Max speed</source>
        <translation>Max. Geschwindigkeit</translation>
    </message>
    <message>
        <source>Deadband (all sticks)</source>
        <translation>Totzone (alle Sticks)</translation>
    </message>
    <message>
        <source>Expo (all sticks)</source>
        <translation>Expo (alle Sticks)</translation>
    </message>
    <message>
        <source>Axes</source>
        <translation>Achsen</translation>
    </message>
    <message>
        <source>Mapping</source>
        <translation>Belegung</translation>
    </message>
    <message>
        <source>Stop manual mode before taking off.</source>
        <translation>Vor dem Abheben die Handsteuerung beenden.</translation>
    </message>
    <message>
        <source>Choose a vehicle first.</source>
        <translation>Zuerst eine Drohne wählen.</translation>
    </message>
    <message>
        <source>That gamepad cannot fly: it has no mapping.</source>
        <translation>Dieses Gamepad kann nicht fliegen: es hat keine Belegung.</translation>
    </message>
    <message>
        <source>Binding cancelled.</source>
        <translation>Belegen abgebrochen.</translation>
    </message>
    <message>
        <source>Loaded %1</source>
        <translation>%1 geladen</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <source>Not saved: %1</source>
        <translation>Nicht gespeichert: %1</translation>
    </message>
    <message>
        <source>E-stop: %1</source>
        <translation>E-STOP: %1</translation>
    </message>
    <message>
        <source>Take-off of %1 refused: %2</source>
        <translation>Abheben von %1 abgelehnt: %2</translation>
    </message>
    <message>
        <source>Landing of %1 refused: %2</source>
        <translation>Landung von %1 abgelehnt: %2</translation>
    </message>
    <message>
        <source>The gamepad flies no vehicle.</source>
        <translation>Das Gamepad fliegt keine Drohne.</translation>
    </message>
    <message>
        <source>The gamepad flies %1.</source>
        <translation>Das Gamepad fliegt %1.</translation>
    </message>
    <message>
        <source>Manual: the sticks fly %1.</source>
        <translation>Hand: die Sticks fliegen %1.</translation>
    </message>
    <message>
        <source>Manual: centre all sticks — %1 holds until then.</source>
        <translation>Hand: alle Sticks zentrieren — %1 hält bis dahin.</translation>
    </message>
    <message>
        <source>Sticks centred: the sticks fly %1.</source>
        <translation>Sticks zentriert: die Sticks fliegen %1.</translation>
    </message>
    <message>
        <source>Manual mode off for %1.</source>
        <translation>Handsteuerung für %1 aus.</translation>
    </message>
    <message>
        <source>Manual mode refused: choose a vehicle first.</source>
        <translation>Handsteuerung abgelehnt: zuerst eine Drohne wählen.</translation>
    </message>
    <message>
        <source>Manual mode refused: no gamepad — plug one in (or check its mapping).</source>
        <translation>Handsteuerung abgelehnt: kein Gamepad — eines anschließen (oder seine Belegung prüfen).</translation>
    </message>
    <message>
        <source>Manual mode refused: %1 is not flying — take off first.</source>
        <translation>Handsteuerung abgelehnt: %1 fliegt nicht — zuerst abheben.</translation>
    </message>
    <message>
        <source>Gamepad lost — %1 holds its setpoint; reconnect and start manual again, or land it.</source>
        <translation>Gamepad verloren — %1 hält seinen Sollwert; neu verbinden und die Handsteuerung wieder starten oder landen.</translation>
    </message>
    <message>
        <source>Gamepad ready.</source>
        <translation>Gamepad bereit.</translation>
    </message>
    <message>
        <source>E-STOP sent to every vehicle — motors off, reboot to fly.</source>
        <translation>E-STOP an alle Drohnen gesendet — Motoren aus, zum Fliegen neu starten.</translation>
    </message>
    <message>
        <source>Taking off %1.</source>
        <translation>%1 hebt ab.</translation>
    </message>
    <message>
        <source>Landing %1.</source>
        <translation>%1 landet.</translation>
    </message>
    <message>
        <source>Target not switched: stop manual mode on %1 first.</source>
        <translation>Ziel nicht gewechselt: zuerst die Handsteuerung von %1 beenden.</translation>
    </message>
    <message>
        <source>The station refused manual mode for %1: %2</source>
        <translation>Die Station hat die Handsteuerung für %1 abgelehnt: %2</translation>
    </message>
    <message>
        <source>Manual mode on %1 ended by the station (%2).</source>
        <translation>Handsteuerung von %1 durch die Station beendet (%2).</translation>
    </message>
    <message>
        <source>Binding cancelled: manual mode is on.</source>
        <translation>Belegen abgebrochen: die Handsteuerung ist an.</translation>
    </message>
    <message>
        <source>Stop manual mode on %1 before switching to %2.</source>
        <translation>Vor dem Wechsel zu %2 die Handsteuerung von %1 beenden.</translation>
    </message>
    <message>
        <source>Stop manual mode before changing a binding.</source>
        <translation>Vor dem Ändern einer Belegung die Handsteuerung beenden.</translation>
    </message>
    <message>
        <source>Plug in a gamepad first.</source>
        <translation>Zuerst ein Gamepad anschließen.</translation>
    </message>
    <message>
        <source>%1 has no mapping (GUID %2): add a line for it to %3.</source>
        <translation>%1 hat keine Belegung (GUID %2): eine Zeile dafür in %3 ergänzen.</translation>
    </message>
    <message>
        <source>no gamepad — plug one in</source>
        <translation>kein Gamepad — eines anschließen</translation>
    </message>
    <message>
        <source>gamepads unavailable</source>
        <translation>Gamepads nicht verfügbar</translation>
    </message>
    <message>
        <source>no gamepad</source>
        <translation>kein Gamepad</translation>
    </message>
    <message>
        <source>manual off</source>
        <translation>Handsteuerung aus</translation>
    </message>
    <message>
        <source>A stick is not centred: manual mode will hold the vehicle until every stick is centred.</source>
        <translation>Ein Stick ist nicht zentriert: die Handsteuerung hält die Drohne, bis alle Sticks zentriert sind.</translation>
    </message>
    <message>
        <source>centre the sticks</source>
        <translation>Sticks zentrieren</translation>
    </message>
    <message>
        <source>A stick was not centred when manual mode started: %1 holds its position until every stick is centred.</source>
        <translation>Beim Start der Handsteuerung war ein Stick nicht zentriert: %1 hält seine Position, bis alle Sticks zentriert sind.</translation>
    </message>
    <message>
        <source>MANUAL — sticks fly</source>
        <translation>HAND — die Sticks fliegen</translation>
    </message>
    <message>
        <source>MANUAL — waiting for the station</source>
        <translation>HAND — warte auf die Station</translation>
    </message>
    <message>
        <source>holding — gamepad lost</source>
        <translation>hält — Gamepad verloren</translation>
    </message>
    <message>
        <source>Gamepad lost: %1 holds its setpoint. Reconnect and start manual again, or land it.</source>
        <translation>Gamepad verloren: %1 hält seinen Sollwert. Neu verbinden und die Handsteuerung wieder starten oder landen.</translation>
    </message>
</context>
<context>
    <name>ns::ui::LanguageMenu</name>
    <message>
        <source>The console will be in %1 from its next start.</source>
        <translation>Die Konsole ist ab dem nächsten Start auf %1.</translation>
    </message>
    <message>
        <source>This start&apos;s language was set by %1, which takes precedence over this menu while it is given.</source>
        <translation>Die Sprache dieses Starts wurde durch %1 festgelegt, das Vorrang vor diesem Menü hat, solange es angegeben ist.</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>Sprache</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Sprache</translation>
    </message>
    <message>
        <source>Now %1; %2 from the next start</source>
        <translation>Jetzt %1; ab dem nächsten Start %2</translation>
    </message>
</context>
<context>
    <name>ns::ui::LogViewerWindow</name>
    <message>
        <source>Log viewer</source>
        <translation>Log-Betrachter</translation>
    </message>
    <message>
        <source>Open a flight log (.nslog) with File → Open log…, or drop one here.</source>
        <translation>Ein Fluglog (.nslog) über Datei → Log öffnen… öffnen oder hierher ziehen.</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>&amp;Open log…</source>
        <translation>Log ö&amp;ffnen…</translation>
    </message>
    <message>
        <source>Export visible range to &amp;CSV…</source>
        <translation>Sichtbaren Bereich als &amp;CSV exportieren…</translation>
    </message>
    <message>
        <source>Export panel to &amp;PNG…</source>
        <translation>Panel als &amp;PNG exportieren…</translation>
    </message>
    <message>
        <source>Check file for &amp;damage</source>
        <translation>Datei auf &amp;Schäden prüfen</translation>
    </message>
    <message>
        <source>No damaged chunks.</source>
        <translation>Keine beschädigten Blöcke.</translation>
    </message>
    <message numerus="yes">
        <source>%n damaged chunk(s) skipped.</source>
        <translation>
            <numerusform>%n beschädigter Block übersprungen.</numerusform>
            <numerusform>%n beschädigte Blöcke übersprungen.</numerusform>
        </translation>
    </message>
    <message>
        <source>&amp;Close</source>
        <translation>&amp;Schließen</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>&amp;Add plot panel</source>
        <translation>Diagramm&amp;panel hinzufügen</translation>
    </message>
    <message>
        <source>&amp;Remove current panel</source>
        <translation>Aktuelles Panel &amp;entfernen</translation>
    </message>
    <message>
        <source>Show &amp;whole recording</source>
        <translation>&amp;Ganze Aufzeichnung zeigen</translation>
    </message>
    <message>
        <source>&amp;Presets</source>
        <translation>&amp;Vorlagen</translation>
    </message>
    <message>
        <source>All vehicles</source>
        <translation>Alle Drohnen</translation>
    </message>
    <message>
        <source>Cannot open the log</source>
        <translation>Das Log lässt sich nicht öffnen</translation>
    </message>
    <message>
        <source>Log viewer — %1</source>
        <translation>Log-Betrachter — %1</translation>
    </message>
    <message>
        <source>%1 vehicles, %2 channels, %3 s</source>
        <translation>%1 Drohnen, %2 Kanäle, %3 s</translation>
    </message>
    <message>
        <source>not closed cleanly (the recorder stopped early): showing what was saved</source>
        <translation>nicht sauber geschlossen (der Rekorder stoppte vorzeitig): gezeigt wird, was gespeichert wurde</translation>
    </message>
    <message numerus="yes">
        <source>%n damaged chunk(s) skipped</source>
        <translation>
            <numerusform>%n beschädigter Block übersprungen</numerusform>
            <numerusform>%n beschädigte Blöcke übersprungen</numerusform>
        </translation>
    </message>
    <message>
        <source>damaged file, showing what could be read: %1</source>
        <translation>beschädigte Datei, gezeigt wird, was lesbar war: %1</translation>
    </message>
    <message>
        <source>Open flight log</source>
        <translation>Fluglog öffnen</translation>
    </message>
    <message>
        <source>Flight logs (*.nslog);;All files (*)</source>
        <translation>Fluglogs (*.nslog);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>No plot panel to export.</source>
        <translation>Kein Diagrammpanel zum Exportieren.</translation>
    </message>
    <message>
        <source>Cannot write %1.</source>
        <translation>%1 lässt sich nicht schreiben.</translation>
    </message>
    <message>
        <source>Export visible range</source>
        <translation>Sichtbaren Bereich exportieren</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>CSV-Dateien (*.csv)</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>Export fehlgeschlagen</translation>
    </message>
    <message>
        <source>Export panel</source>
        <translation>Panel exportieren</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>PNG-Bilder (*.png)</translation>
    </message>
    <message>
        <source>Open &amp;log…</source>
        <translation>&amp;Log öffnen…</translation>
    </message>
    <message>
        <source>No log to export.</source>
        <translation>Kein Log zum Exportieren.</translation>
    </message>
</context>
<context>
    <name>ns::ui::MainWindow</name>
    <message>
        <source>Land all</source>
        <translation>Alle landen</translation>
    </message>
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
    <message>
        <source>Reboot</source>
        <translation>Neu starten</translation>
    </message>
    <message>
        <source>Reboot the selection, or every vehicle (R)</source>
        <translation>Die Auswahl oder alle Drohnen neu starten (R)</translation>
    </message>
    <message>
        <source>Reboot all</source>
        <translation>Alle neu starten</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Vehicle console</source>
        <translation>Konsole der Drohne</translation>
    </message>
    <message>
        <source>The console lines of the selected vehicle (or double-click it in the swarm table)</source>
        <translation>Die Konsolenzeilen der gewählten Drohne (oder Doppelklick auf sie in der Schwarmtabelle)</translation>
    </message>
</context>
<context>
    <name>ns::ui::QuitGuard</name>
    <message>
        <source>1 vehicle is airborne.</source>
        <translation>1 Drohne ist in der Luft.</translation>
    </message>
    <message numerus="yes">
        <source>%n vehicles are airborne.</source>
        <translation>
            <numerusform>%n Drohne ist in der Luft.</numerusform>
            <numerusform>%n Drohnen sind in der Luft.</numerusform>
        </translation>
    </message>
    <message>
        <source>Quit nanoswarm</source>
        <translation>nanoswarm beenden</translation>
    </message>
    <message>
        <source>Land all and quit when they are down, E-STOP them and quit, or keep flying.</source>
        <translation>Alle landen und beenden, sobald sie unten sind, per E-STOP stoppen und beenden, oder weiterfliegen.</translation>
    </message>
    <message>
        <source>Land all</source>
        <translation>Alle landen</translation>
    </message>
    <message>
        <source>E-STOP</source>
        <translation>E-STOP</translation>
    </message>
    <message>
        <source>Landing every vehicle; nanoswarm quits when they are down.</source>
        <translation>Alle Drohnen landen; nanoswarm wird beendet, sobald sie unten sind.</translation>
    </message>
</context>
<context>
    <name>ns::ui::RecorderControls</name>
    <message>
        <source>Recorder</source>
        <translation>Rekorder</translation>
    </message>
    <message>
        <source>Start or stop recording everything to a flight log</source>
        <translation>Aufzeichnung von allem in ein Fluglog starten oder stoppen</translation>
    </message>
    <message>
        <source>Auto-record</source>
        <translation>Automatisch aufzeichnen</translation>
    </message>
    <message>
        <source>Record while any vehicle is flying</source>
        <translation>Aufzeichnen, solange eine Drohne fliegt</translation>
    </message>
    <message>
        <source>Export CSV…</source>
        <translation>CSV exportieren…</translation>
    </message>
    <message>
        <source>Cannot start a recording: %1</source>
        <translation>Aufzeichnung kann nicht gestartet werden: %1</translation>
    </message>
    <message>
        <source>■ Stop recording</source>
        <translation>■ Aufzeichnung stoppen</translation>
    </message>
    <message>
        <source>● Record</source>
        <translation>● Aufzeichnen</translation>
    </message>
    <message>
        <source>REC (auto) %1  %2</source>
        <translation>REC (auto) %1  %2</translation>
    </message>
    <message>
        <source>REC %1  %2</source>
        <translation>REC %1  %2</translation>
    </message>
    <message>
        <source>not recording</source>
        <translation>keine Aufzeichnung</translation>
    </message>
    <message>
        <source>last: %1</source>
        <translation>zuletzt: %1</translation>
    </message>
    <message>
        <source>(error: %1)</source>
        <translation>(Fehler: %1)</translation>
    </message>
    <message>
        <source>Export CSV</source>
        <translation>CSV-Export</translation>
    </message>
    <message>
        <source>An export is still running.</source>
        <translation>Ein Export läuft noch.</translation>
    </message>
    <message>
        <source>Export a flight log as CSV</source>
        <translation>Ein Fluglog als CSV exportieren</translation>
    </message>
    <message>
        <source>Flight logs (*.nslog)</source>
        <translation>Fluglogs (*.nslog)</translation>
    </message>
    <message>
        <source>One file per vehicle (time + one column per channel)</source>
        <translation>Eine Datei pro Drohne (Zeit + eine Spalte pro Kanal)</translation>
    </message>
    <message>
        <source>Long format (t_s, vehicle, channel, value)</source>
        <translation>Langformat (t_s, vehicle, channel, value)</translation>
    </message>
    <message>
        <source>Layout:</source>
        <translation>Aufbau:</translation>
    </message>
    <message>
        <source>Export CSV into</source>
        <translation>CSV exportieren nach</translation>
    </message>
    <message numerus="yes">
        <source>%n file(s) written:</source>
        <translation>
            <numerusform>%n Datei geschrieben:</numerusform>
            <numerusform>%n Dateien geschrieben:</numerusform>
        </translation>
    </message>
    <message>
        <source>Export failed: %1</source>
        <translation>Export fehlgeschlagen: %1</translation>
    </message>
</context>
<context>
    <name>ns::ui::RosterEditor</name>
    <message>
        <source>Line %1, field %2.</source>
        <translation>Zeile %1, Feld %2.</translation>
    </message>
    <message>
        <source>Line %1.</source>
        <translation>Zeile %1.</translation>
    </message>
    <message>
        <source>Field %1.</source>
        <translation>Feld %1.</translation>
    </message>
    <message>
        <source>The running station keeps the roster it was started with. An edited roster takes effect on the next start: save it and run nanoswarm --roster FILE.</source>
        <translation>Die laufende Station behält die Schwarmliste, mit der sie gestartet wurde. Eine geänderte Liste gilt ab dem nächsten Start: speichern und nanoswarm --roster DATEI starten.</translation>
    </message>
    <message>
        <source>Add vehicle</source>
        <translation>Drohne hinzufügen</translation>
    </message>
    <message>
        <source>Duplicate</source>
        <translation>Duplizieren</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Entfernen</translation>
    </message>
    <message>
        <source>Check</source>
        <translation>Prüfen</translation>
    </message>
    <message>
        <source>Open…</source>
        <translation>Öffnen…</translation>
    </message>
    <message>
        <source>Save as…</source>
        <translation>Speichern unter…</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Schließen</translation>
    </message>
    <message>
        <source>The roster is valid.</source>
        <translation>Die Schwarmliste ist gültig.</translation>
    </message>
    <message>
        <source>%1: not changed — %2</source>
        <translation>%1: nicht geändert — %2</translation>
    </message>
    <message>
        <source>Not loaded: %1</source>
        <translation>Nicht geladen: %1</translation>
    </message>
    <message>
        <source>Not loaded: %1: %2</source>
        <translation>Nicht geladen: %1: %2</translation>
    </message>
    <message>
        <source>Not saved: %1</source>
        <translation>Nicht gespeichert: %1</translation>
    </message>
    <message>
        <source>Open roster</source>
        <translation>Schwarmliste öffnen</translation>
    </message>
    <message>
        <source>Roster (*.yaml *.yml)</source>
        <translation>Schwarmliste (*.yaml *.yml)</translation>
    </message>
    <message>
        <source>Save roster as</source>
        <translation>Schwarmliste speichern unter</translation>
    </message>
    <message>
        <source>untitled roster</source>
        <translation>unbenannte Schwarmliste</translation>
    </message>
    <message>
        <source>Roster — %1%2</source>
        <translation>Schwarmliste — %1%2</translation>
    </message>
    <message>
        <source>Open roster…</source>
        <translation>Schwarmliste öffnen…</translation>
    </message>
    <message>
        <source>Edit roster…</source>
        <translation>Schwarmliste bearbeiten…</translation>
    </message>
    <message>
        <source>Save roster as…</source>
        <translation>Schwarmliste speichern unter…</translation>
    </message>
</context>
<context>
    <name>ns::ui::RosterTableModel</name>
    <message>
        <source>On</source>
        <translation>An</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>URI</source>
        <translation>URI</translation>
    </message>
    <message>
        <source>Rigid body</source>
        <translation>Starrkörper</translation>
    </message>
    <message>
        <source>x₀ (m)</source>
        <translation>x₀ (m)</translation>
    </message>
    <message>
        <source>y₀ (m)</source>
        <translation>y₀ (m)</translation>
    </message>
    <message>
        <source>z₀ (m)</source>
        <translation>z₀ (m)</translation>
    </message>
    <message>
        <source>Marker calibration roll, pitch, yaw (°)</source>
        <translation>Markerkalibrierung Rollen, Nicken, Gieren (°)</translation>
    </message>
    <message>
        <source>Mass (g)</source>
        <translation>Masse (g)</translation>
    </message>
    <message>
        <source>Type</source>
        <translation>Typ</translation>
    </message>
    <message>
        <source>q_bm from the roster; the station applies it to the poses</source>
        <translation>q_bm aus der Schwarmliste; die Station wendet es auf die Posen an</translation>
    </message>
    <message>
        <source>None: the vehicle&apos;s own calibration is used. Type roll, pitch, yaw in degrees to set one.</source>
        <translation>Keine: die eigene Kalibrierung der Drohne wird verwendet. Zum Setzen Rollen, Nicken, Gieren in Grad eingeben.</translation>
    </message>
    <message>
        <source>Written to the vehicle&apos;s veh.mass at connect</source>
        <translation>Wird beim Verbinden in veh.mass der Drohne geschrieben</translation>
    </message>
    <message>
        <source>Empty: the vehicle keeps its own mass parameter</source>
        <translation>Leer: die Drohne behält ihren eigenen Masseparameter</translation>
    </message>
    <message>
        <source>radio://&lt;dongle&gt;/&lt;channel&gt;/&lt;rate&gt;/&lt;address&gt; or udp://host:port</source>
        <translation>radio://&lt;Dongle&gt;/&lt;Kanal&gt;/&lt;Rate&gt;/&lt;Adresse&gt; oder udp://host:port</translation>
    </message>
    <message>
        <source>none</source>
        <translation>keine</translation>
    </message>
    <message>
        <source>(vehicle&apos;s)</source>
        <translation>(der Drohne)</translation>
    </message>
    <message>
        <source>a vehicle needs a name</source>
        <translation>eine Drohne braucht einen Namen</translation>
    </message>
    <message>
        <source>a rigid-body id is a whole number from 0 to 2147483647</source>
        <translation>eine Starrkörper-ID ist eine ganze Zahl von 0 bis 2147483647</translation>
    </message>
    <message>
        <source>a position in metres, e.g. 0.5</source>
        <translation>eine Position in Metern, z. B. 0.5</translation>
    </message>
    <message>
        <source>three angles in degrees: roll, pitch, yaw</source>
        <translation>drei Winkel in Grad: Rollen, Nicken, Gieren</translation>
    </message>
    <message>
        <source>roll and pitch must be within ±28.6° (0.5 rad)</source>
        <translation>Rollen und Nicken müssen innerhalb von ±28.6° (0.5 rad) liegen</translation>
    </message>
    <message>
        <source>mass in grams, between 5 and 500</source>
        <translation>Masse in Gramm, zwischen 5 und 500</translation>
    </message>
</context>
<context>
    <name>ns::ui::Translator</name>
    <message>
        <source>Language of the console: en, sk or de (default: the one chosen in View → Language, else the system&apos;s).</source>
        <translation>Sprache der Konsole: en, sk oder de (Standard: die unter Ansicht → Sprache gewählte, sonst die des Systems).</translation>
    </message>
</context>
<context>
    <name>ns::ui::TuningController</name>
    <message>
        <source>Gains</source>
        <translation>Verstärkungen</translation>
    </message>
    <message>
        <source>Step test</source>
        <translation>Sprungtest</translation>
    </message>
    <message>
        <source>%1: no parameter table yet (connect it first)</source>
        <translation>%1: noch keine Parametertabelle (zuerst verbinden)</translation>
    </message>
    <message>
        <source>%1: %2 parameters, %3 values known</source>
        <translation>%1: %2 Parameter, %3 Werte bekannt</translation>
    </message>
    <message>
        <source>%1: reading parameters %2/%3</source>
        <translation>%1: Parameter werden gelesen %2/%3</translation>
    </message>
    <message>
        <source>%1: %2 parameter(s) could not be read</source>
        <translation>%1: Parameter nicht lesbar: %2</translation>
    </message>
    <message>
        <source>%1: %2 = %3 (confirmed)</source>
        <translation>%1: %2 = %3 (bestätigt)</translation>
    </message>
    <message>
        <source>%1: %2: write failed (%3)</source>
        <translation>%1: %2: Schreiben fehlgeschlagen (%3)</translation>
    </message>
    <message>
        <source>No vehicle to apply the gains to.</source>
        <translation>Keine Drohne, auf die die Verstärkungen angewendet werden können.</translation>
    </message>
    <message>
        <source>Applied: %1 write(s) confirmed.</source>
        <translation>Angewendet: bestätigte Schreibvorgänge: %1.</translation>
    </message>
    <message>
        <source>%1 of %2 write(s) failed: %3</source>
        <translation>Schreibvorgänge fehlgeschlagen: %1 von %2: %3</translation>
    </message>
    <message>
        <source>%1: %2: %3</source>
        <translation>%1: %2: %3</translation>
    </message>
    <message>
        <source>Save gain profile</source>
        <translation>Verstärkungsprofil speichern</translation>
    </message>
    <message>
        <source>Gain profiles (*.yaml *.yml)</source>
        <translation>Verstärkungsprofile (*.yaml *.yml)</translation>
    </message>
    <message>
        <source>Saved %1 gain(s) to %2</source>
        <translation>Verstärkungen (%1) in %2 gespeichert</translation>
    </message>
    <message>
        <source>Load gain profile</source>
        <translation>Verstärkungsprofil laden</translation>
    </message>
    <message>
        <source>Loaded %1 of %2 value(s) into the editors; Apply writes them.</source>
        <translation>In die Editoren geladen: %1 von %2 Werten; Anwenden schreibt sie.</translation>
    </message>
    <message>
        <source>Some entries were left out:
%1</source>
        <translation>Einige Einträge wurden ausgelassen:
%1</translation>
    </message>
</context>
<context>
    <name>ns::station::AxisMonitorModel</name>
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
    <name>ns::station::GamepadAction</name>
    <message>
        <source>Forward / back (x)</source>
        <translation>Vor / zurück (x)</translation>
    </message>
    <message>
        <source>Left / right (y)</source>
        <translation>Links / rechts (y)</translation>
    </message>
    <message>
        <source>Up / down (z)</source>
        <translation>Hoch / runter (z)</translation>
    </message>
    <message>
        <source>Yaw (counter-clockwise)</source>
        <translation>Gieren (gegen den Uhrzeigersinn)</translation>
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
        <source>E-stop</source>
        <translation>E-STOP</translation>
    </message>
    <message>
        <source>Manual mode on / off</source>
        <translation>Handsteuerung an / aus</translation>
    </message>
    <message>
        <source>Next vehicle</source>
        <translation>Nächste Drohne</translation>
    </message>
    <message>
        <source>Previous vehicle</source>
        <translation>Vorherige Drohne</translation>
    </message>
</context>
<context>
    <name>ns::station::MappingEditorModel</name>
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
    <message>
        <source> (inverted)</source>
        <translation> (invertiert)</translation>
    </message>
</context>
<context>
    <name>ns::ui::TrajectoryPanel</name>
    <message>
        <source>Trajectory</source>
        <translation>Trajektorie</translation>
    </message>
    <message>
        <source>none loaded</source>
        <translation>keine geladen</translation>
    </message>
    <message>
        <source>Open file…</source>
        <translation>Datei öffnen…</translation>
    </message>
    <message>
        <source>Unload</source>
        <translation>Entladen</translation>
    </message>
    <message>
        <source>Generate</source>
        <translation>Erzeugen</translation>
    </message>
    <message>
        <source>Figure-8</source>
        <translation>Acht</translation>
    </message>
    <message>
        <source>Circle</source>
        <translation>Kreis</translation>
    </message>
    <message>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <source> m/s</source>
        <translation> m/s</translation>
    </message>
    <message>
        <source>Shape</source>
        <translation>Form</translation>
    </message>
    <message>
        <source>Size</source>
        <translation>Größe</translation>
    </message>
    <message>
        <source>Peak speed</source>
        <translation>Höchstgeschwindigkeit</translation>
    </message>
    <message>
        <source>Height</source>
        <translation>Höhe</translation>
    </message>
    <message>
        <source>How it is flown</source>
        <translation>Wie sie geflogen wird</translation>
    </message>
    <message>
        <source>Above 1 slower, below 1 faster</source>
        <translation>Über 1 langsamer, unter 1 schneller</translation>
    </message>
    <message>
        <source>Relative (from where each vehicle hovers)</source>
        <translation>Relativ (ab dem Schwebepunkt jeder Drohne)</translation>
    </message>
    <message>
        <source>Reversed</source>
        <translation>Rückwärts</translation>
    </message>
    <message>
        <source>Time scale</source>
        <translation>Zeitfaktor</translation>
    </message>
    <message>
        <source>Check</source>
        <translation>Prüfen</translation>
    </message>
    <message>
        <source>Check the selection</source>
        <translation>Auswahl prüfen</translation>
    </message>
    <message>
        <source>Vehicle</source>
        <translation>Drohne</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>Ergebnis</translation>
    </message>
    <message>
        <source>Upload and start</source>
        <translation>Hochladen und starten</translation>
    </message>
    <message>
        <source>Upload to the selection</source>
        <translation>Auf die Auswahl hochladen</translation>
    </message>
    <message>
        <source>Start the selection</source>
        <translation>Auswahl starten</translation>
    </message>
    <message>
        <source>Start all (broadcast)</source>
        <translation>Alle starten (Broadcast)</translation>
    </message>
    <message>
        <source>Open a trajectory</source>
        <translation>Eine Trajektorie öffnen</translation>
    </message>
    <message>
        <source>Trajectories (*.csv);;All files (*)</source>
        <translation>Trajektorien (*.csv);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Open</source>
        <translation>Öffnen</translation>
    </message>
    <message>
        <source>Upload</source>
        <translation>Hochladen</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Starten</translation>
    </message>
    <message>
        <source>%1: done</source>
        <translation>%1: erledigt</translation>
    </message>
    <message>
        <source>%1 refused: %2</source>
        <translation>%1 abgelehnt: %2</translation>
    </message>
    <message>
        <source>%1: %2 pieces, %3 s</source>
        <translation>%1: %2 Stücke, %3 s</translation>
    </message>
    <message>
        <source>pass</source>
        <translation>bestanden</translation>
    </message>
    <message>
        <source>fail: %1</source>
        <translation>nicht bestanden: %1</translation>
    </message>
    <message>
        <source>%1: %p%</source>
        <translation>%1: %p%</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
</context>
<context>
    <name>EngineMessage</name>
    <message>
        <source>no enabled vehicle in the roster</source>
        <translation>keine aktivierte Drohne in der Liste</translation>
    </message>
    <message>
        <source>%1: no such vehicle in the roster</source>
        <translation>%1: keine solche Drohne in der Liste</translation>
    </message>
    <message>
        <source>%1: no such (enabled) vehicle</source>
        <translation>%1: keine solche (aktivierte) Drohne</translation>
    </message>
    <message>
        <source>%1: disabled in the roster</source>
        <translation>%1: in der Liste deaktiviert</translation>
    </message>
    <message>
        <source>%1: %P</source>
        <translation>%1: %P</translation>
    </message>
    <message>
        <source>%1: no link</source>
        <translation>%1: keine Verbindung</translation>
    </message>
    <message>
        <source>%1: not connected (%P)</source>
        <translation>%1: nicht verbunden (%P)</translation>
    </message>
    <message>
        <source>%1: %P, not on the ground</source>
        <translation>%1: %P, nicht am Boden</translation>
    </message>
    <message>
        <source>%1: %P, not hovering</source>
        <translation>%1: %P, schwebt nicht</translation>
    </message>
    <message>
        <source>%1: not tracked by the motion capture</source>
        <translation>%1: vom Motion Capture nicht erfasst</translation>
    </message>
    <message>
        <source>e-stopped — reboot it first</source>
        <translation>per E-STOP gestoppt — erst neu starten</translation>
    </message>
    <message>
        <source>link lost</source>
        <translation>Verbindung verloren</translation>
    </message>
    <message>
        <source>link lost (%1)</source>
        <translation>Verbindung verloren (%1)</translation>
    </message>
    <message>
        <source>no reports from it for %1 s — connect it again</source>
        <translation>seit %1 s keine Meldungen — erneut verbinden</translation>
    </message>
    <message>
        <source>take-off height %1 m is outside the flight bounds</source>
        <translation>Abhebehöhe %1 m liegt außerhalb der Fluggrenzen</translation>
    </message>
    <message>
        <source>take-off refused: %P</source>
        <translation>Abheben abgelehnt: %P</translation>
    </message>
    <message>
        <source>taking off to %1 m</source>
        <translation>hebt ab auf %1 m</translation>
    </message>
    <message>
        <source>go-to without targets</source>
        <translation>Anflug ohne Ziele</translation>
    </message>
    <message>
        <source>go-to refused: %P</source>
        <translation>Anflug abgelehnt: %P</translation>
    </message>
    <message>
        <source>go-to refused: %1 s is too short, the limits need %2 s</source>
        <translation>Anflug abgelehnt: %1 s sind zu kurz, die Grenzen verlangen %2 s</translation>
    </message>
    <message>
        <source>%1: two targets</source>
        <translation>%1: zwei Ziele</translation>
    </message>
    <message>
        <source>%1: link lost — its watchdog holds, then lands it</source>
        <translation>%1: Verbindung verloren — sein Watchdog hält ihn und landet ihn dann</translation>
    </message>
    <message>
        <source>%1: target outside the flight bounds</source>
        <translation>%1: Ziel außerhalb der Fluggrenzen</translation>
    </message>
    <message>
        <source>%1 and %2 would come within %3 m of each other (%4 s into the move)</source>
        <translation>%1 und %2 kämen einander bis auf %3 m nahe (%4 s nach Beginn der Bewegung)</translation>
    </message>
    <message>
        <source>%1 and %2 would come within %3 m of each other</source>
        <translation>%1 und %2 kämen einander bis auf %3 m nahe</translation>
    </message>
    <message>
        <source>go-to: %1 vehicle(s), %2 s</source>
        <translation>Anflug: %1 Drohne(n), %2 s</translation>
    </message>
    <message>
        <source>formation: %P of %1</source>
        <translation>Formation: %P aus %1</translation>
    </message>
    <message>
        <source>landing: %1</source>
        <translation>landet: %1</translation>
    </message>
    <message>
        <source>EMERGENCY STOP: all</source>
        <translation>NOTHALT: alle</translation>
    </message>
    <message>
        <source>EMERGENCY STOP: %1</source>
        <translation>NOTHALT: %1</translation>
    </message>
    <message>
        <source>the manual pilot flies %1 already</source>
        <translation>der Handpilot fliegt bereits %1</translation>
    </message>
    <message>
        <source>the manual pilot flies nothing</source>
        <translation>der Handpilot fliegt nichts</translation>
    </message>
    <message>
        <source>manual pilot engaged</source>
        <translation>Handpilot aktiv</translation>
    </message>
    <message>
        <source>manual pilot: centre the sticks to engage</source>
        <translation>Handpilot: zum Aktivieren die Knüppel zentrieren</translation>
    </message>
    <message>
        <source>manual pilot off</source>
        <translation>Handpilot aus</translation>
    </message>
    <message>
        <source>gamepad input back: manual pilot resumed</source>
        <translation>Gamepad-Eingabe zurück: Handpilot fliegt weiter</translation>
    </message>
    <message>
        <source>gamepad input back: centre the sticks to resume</source>
        <translation>Gamepad-Eingabe zurück: zum Weiterfliegen die Knüppel zentrieren</translation>
    </message>
    <message>
        <source>gamepad input stale: holding position</source>
        <translation>Gamepad-Eingabe veraltet: hält die Position</translation>
    </message>
    <message>
        <source>in the air without a link: its watchdog holds, then lands</source>
        <translation>in der Luft ohne Verbindung: sein Watchdog hält ihn, dann landet er</translation>
    </message>
    <message>
        <source>airborne, hovering</source>
        <translation>in der Luft, schwebt</translation>
    </message>
    <message>
        <source>take-off did not complete (vehicle state %1)</source>
        <translation>Abheben nicht abgeschlossen (Zustand der Drohne %1)</translation>
    </message>
    <message>
        <source>landed</source>
        <translation>gelandet</translation>
    </message>
    <message>
        <source>no touch-down yet, asking again</source>
        <translation>noch nicht aufgesetzt, fordert erneut an</translation>
    </message>
    <message>
        <source>touch-down not confirmed; assuming it is down</source>
        <translation>Aufsetzen nicht bestätigt; wird als gelandet angenommen</translation>
    </message>
    <message>
        <source>down (its watchdog landed it)</source>
        <translation>unten (sein Watchdog hat ihn gelandet)</translation>
    </message>
    <message>
        <source>taking off by itself after the outage (a stale setpoint?): landing it</source>
        <translation>hebt nach dem Ausfall von selbst ab (veralteter Sollwert?): wird gelandet</translation>
    </message>
    <message>
        <source>airborne after an outage its watchdog should have ended: landing it</source>
        <translation>in der Luft nach einem Ausfall, den sein Watchdog hätte beenden sollen: wird gelandet</translation>
    </message>
    <message>
        <source>link back in time: hovering again</source>
        <translation>Verbindung rechtzeitig zurück: schwebt wieder</translation>
    </message>
    <message>
        <source>connecting to %1</source>
        <translation>verbindet mit %1</translation>
    </message>
    <message>
        <source>reconnecting to %1</source>
        <translation>verbindet erneut mit %1</translation>
    </message>
    <message>
        <source>rebooted: connecting again</source>
        <translation>neu gestartet: verbindet erneut</translation>
    </message>
    <message>
        <source>connect failed: %1</source>
        <translation>Verbinden fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>%1: still connecting</source>
        <translation>%1: verbindet noch</translation>
    </message>
    <message>
        <source>parameter TOC: %1 entries</source>
        <translation>Parameter-TOC: %1 Einträge</translation>
    </message>
    <message>
        <source>parameter TOC: %1 entries (from the cache)</source>
        <translation>Parameter-TOC: %1 Einträge (aus dem Cache)</translation>
    </message>
    <message>
        <source>log TOC: %1 variables</source>
        <translation>Log-TOC: %1 Variablen</translation>
    </message>
    <message>
        <source>log TOC: %1 variables (from the cache)</source>
        <translation>Log-TOC: %1 Variablen (aus dem Cache)</translation>
    </message>
    <message>
        <source>not in the log TOC, not logged: %1</source>
        <translation>nicht im Log-TOC, nicht geloggt: %1</translation>
    </message>
    <message>
        <source>connected (no telemetry)</source>
        <translation>verbunden (ohne Telemetrie)</translation>
    </message>
    <message>
        <source>connected</source>
        <translation>verbunden</translation>
    </message>
    <message>
        <source>link back</source>
        <translation>Verbindung zurück</translation>
    </message>
    <message>
        <source>vehicle clock restarted (reboot?)</source>
        <translation>Uhr der Drohne neu gestartet (Neustart?)</translation>
    </message>
    <message>
        <source>%1: not on a radio link (reboot it by hand)</source>
        <translation>%1: keine Funkverbindung (von Hand neu starten)</translation>
    </message>
    <message>
        <source>%1: %P — land it first (a reboot stops the motors)</source>
        <translation>%1: %P — erst landen (ein Neustart hält die Motoren an)</translation>
    </message>
    <message>
        <source>reboot refused: %P</source>
        <translation>Neustart abgelehnt: %P</translation>
    </message>
    <message>
        <source>rebooting</source>
        <translation>startet neu</translation>
    </message>
    <message>
        <source>console: %1</source>
        <translation>Konsole: %1</translation>
    </message>
    <message>
        <source>%1: %2: %3</source>
        <translation>%1: %2: %3</translation>
    </message>
    <message>
        <source>%1: reading the parameters: %2</source>
        <translation>%1: Lesen der Parameter: %2</translation>
    </message>
    <message>
        <source>%1: no parameter table yet (not connected?)</source>
        <translation>%1: noch keine Parametertabelle (nicht verbunden?)</translation>
    </message>
    <message>
        <source>trajectory: %1, %2 pieces</source>
        <translation>Trajektorie: %1, %2 Abschnitte</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>no %1: %2</source>
        <translation>keine Form %1: %2</translation>
    </message>
    <message>
        <source>the trajectory&apos;s height must be above the ground</source>
        <translation>die Höhe der Trajektorie muss über dem Boden liegen</translation>
    </message>
    <message>
        <source>trajectory unloaded</source>
        <translation>Trajektorie entladen</translation>
    </message>
    <message>
        <source>upload refused: no trajectory loaded</source>
        <translation>Hochladen abgelehnt: keine Trajektorie geladen</translation>
    </message>
    <message>
        <source>upload refused: %P</source>
        <translation>Hochladen abgelehnt: %P</translation>
    </message>
    <message>
        <source>%1: an upload is running</source>
        <translation>%1: ein Hochladen läuft</translation>
    </message>
    <message>
        <source>%1: flying a trajectory</source>
        <translation>%1: fliegt eine Trajektorie</translation>
    </message>
    <message>
        <source>uploading the trajectory to %1 vehicle(s)</source>
        <translation>Trajektorie wird auf %1 Drohne(n) hochgeladen</translation>
    </message>
    <message>
        <source>trajectory uploaded and defined</source>
        <translation>Trajektorie hochgeladen und definiert</translation>
    </message>
    <message>
        <source>trajectory upload failed: %1</source>
        <translation>Hochladen der Trajektorie fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>start refused: no trajectory loaded</source>
        <translation>Start abgelehnt: keine Trajektorie geladen</translation>
    </message>
    <message>
        <source>start refused: %P</source>
        <translation>Start abgelehnt: %P</translation>
    </message>
    <message>
        <source>start refused: %1</source>
        <translation>Start abgelehnt: %1</translation>
    </message>
    <message>
        <source>%1: this trajectory is not uploaded to it</source>
        <translation>%1: diese Trajektorie ist nicht auf ihn hochgeladen</translation>
    </message>
    <message>
        <source>trajectory started: %1</source>
        <translation>Trajektorie gestartet: %1</translation>
    </message>
    <message>
        <source>trajectory started: %1 (broadcast)</source>
        <translation>Trajektorie gestartet: %1 (Broadcast)</translation>
    </message>
    <message>
        <source>trajectory not started: %1; hovering</source>
        <translation>Trajektorie nicht gestartet: %1; schwebt</translation>
    </message>
    <message>
        <source>a step test is running already (%1)</source>
        <translation>ein Sprungtest läuft bereits (%1)</translation>
    </message>
    <message>
        <source>step test refused: %1 is still moving to its hover point</source>
        <translation>Sprungtest abgelehnt: %1 fliegt noch zu seinem Schwebepunkt</translation>
    </message>
    <message>
        <source>step test refused: %1: %P, not hovering</source>
        <translation>Sprungtest abgelehnt: %1: %P, schwebt nicht</translation>
    </message>
    <message>
        <source>step test refused: amplitude must be 0.01–2 m and the hold 0.5–20 s</source>
        <translation>Sprungtest abgelehnt: die Amplitude muss 0,01–2 m und das Halten 0,5–20 s betragen</translation>
    </message>
    <message>
        <source>step test refused: %1: not tracked by the motion capture</source>
        <translation>Sprungtest abgelehnt: %1: vom Motion Capture nicht erfasst</translation>
    </message>
    <message>
        <source>step test refused: %P</source>
        <translation>Sprungtest abgelehnt: %P</translation>
    </message>
    <message>
        <source>step test refused: the stepped point is outside the bounds</source>
        <translation>Sprungtest abgelehnt: der Sprungpunkt liegt außerhalb der Grenzen</translation>
    </message>
    <message>
        <source>no step test is running</source>
        <translation>kein Sprungtest läuft</translation>
    </message>
    <message>
        <source>step test: %1 m on %2, %3 s each way</source>
        <translation>Sprungtest: %1 m auf %2, %3 s je Richtung</translation>
    </message>
    <message>
        <source>step test: %1</source>
        <translation>Sprungtest: %1</translation>
    </message>
    <message>
        <source>step test: rise %1 s, overshoot %2 %, settling %3 s, RMSE %4 m</source>
        <translation>Sprungtest: Anstieg %1 s, Überschwingen %2 %, Einschwingen %3 s, RMSE %4 m</translation>
    </message>
    <message>
        <source>extra telemetry: %1 is not connected</source>
        <translation>zusätzliche Telemetrie: %1 ist nicht verbunden</translation>
    </message>
    <message>
        <source>extra telemetry: %1 has no %2 in its log TOC</source>
        <translation>zusätzliche Telemetrie: %1 hat kein %2 im Log-TOC</translation>
    </message>
    <message>
        <source>extra telemetry: no variables, or a period below 10 ms</source>
        <translation>zusätzliche Telemetrie: keine Variablen oder eine Periode unter 10 ms</translation>
    </message>
    <message>
        <source>extra telemetry: %1: %2</source>
        <translation>zusätzliche Telemetrie: %1: %2</translation>
    </message>
    <message>
        <source>marker calibration: no vehicle %1</source>
        <translation>Marker-Kalibrierung: keine Drohne %1</translation>
    </message>
    <message>
        <source>marker calibration: not a unit quaternion</source>
        <translation>Marker-Kalibrierung: keine Einheitsquaternion</translation>
    </message>
    <message>
        <source>marker calibration: %1 is not a radio vehicle; put the q_bm in the roster and restart the station</source>
        <translation>Marker-Kalibrierung: %1 ist keine Funkdrohne; q_bm in die Liste eintragen und die Station neu starten</translation>
    </message>
    <message>
        <source>marker calibration: this station does not apply q_bm (StationConfig::applyMarkerCalibration is off)</source>
        <translation>Marker-Kalibrierung: diese Station wendet q_bm nicht an (StationConfig::applyMarkerCalibration ist aus)</translation>
    </message>
    <message>
        <source>marker calibration applied by the station</source>
        <translation>Marker-Kalibrierung von der Station angewandt</translation>
    </message>
    <message>
        <source>%1 not connected: its calib.qbm* are zeroed at the next connect</source>
        <translation>%1 nicht verbunden: seine calib.qbm* werden beim nächsten Verbinden genullt</translation>
    </message>
    <message>
        <source>%1: writing %2 failed; the vehicle may apply q_bm again</source>
        <translation>%1: Schreiben von %2 fehlgeschlagen; die Drohne wendet q_bm womöglich erneut an</translation>
    </message>
    <message>
        <source>%1: writing %2 failed</source>
        <translation>%1: Schreiben von %2 fehlgeschlagen</translation>
    </message>
    <message>
        <source>%1: no such enabled vehicle</source>
        <translation>%1: keine solche aktivierte Drohne</translation>
    </message>
    <message>
        <source>%1: two paths, or an empty one</source>
        <translation>%1: zwei Bahnen oder eine leere</translation>
    </message>
    <message>
        <source>%1: the path does not start where it hovers</source>
        <translation>%1: die Bahn beginnt nicht dort, wo er schwebt</translation>
    </message>
    <message>
        <source>%1: the path leaves the flight bounds or is too fast</source>
        <translation>%1: die Bahn verlässt die Fluggrenzen oder ist zu schnell</translation>
    </message>
    <message>
        <source>calibration motion refused: %P</source>
        <translation>Kalibrierbewegung abgelehnt: %P</translation>
    </message>
    <message>
        <source>calibration: no vehicles</source>
        <translation>Kalibrierung: keine Drohnen</translation>
    </message>
    <message>
        <source>calibration: at most 32 vehicles at a time</source>
        <translation>Kalibrierung: höchstens 32 Drohnen auf einmal</translation>
    </message>
    <message>
        <source>calibration: no enabled vehicle %1</source>
        <translation>Kalibrierung: keine aktivierte Drohne %1</translation>
    </message>
    <message>
        <source>calibration: %1 is not connected</source>
        <translation>Kalibrierung: %1 ist nicht verbunden</translation>
    </message>
    <message>
        <source>calibration: %1 must be on the ground (it is %P)</source>
        <translation>Kalibrierung: %1 muss am Boden sein (ist: %P)</translation>
    </message>
    <message>
        <source>calibration: the motion capture does not see %1</source>
        <translation>Kalibrierung: das Motion Capture sieht %1 nicht</translation>
    </message>
    <message>
        <source>calibration: already started</source>
        <translation>Kalibrierung: bereits gestartet</translation>
    </message>
    <message>
        <source>calibration: nothing to calibrate</source>
        <translation>Kalibrierung: nichts zu kalibrieren</translation>
    </message>
    <message>
        <source>calibration: no result to accept</source>
        <translation>Kalibrierung: kein Ergebnis zum Übernehmen</translation>
    </message>
    <message>
        <source>calibration: nothing valid to apply</source>
        <translation>Kalibrierung: nichts Gültiges anzuwenden</translation>
    </message>
    <message>
        <source>idle</source>
        <translation>untätig</translation>
    </message>
    <message>
        <source>waiting for the link</source>
        <translation>wartet auf die Verbindung</translation>
    </message>
    <message>
        <source>parameter TOC %1/%2</source>
        <translation>Parameter-TOC %1/%2</translation>
    </message>
    <message>
        <source>configuring</source>
        <translation>wird konfiguriert</translation>
    </message>
    <message>
        <source>log TOC %1/%2</source>
        <translation>Log-TOC %1/%2</translation>
    </message>
    <message>
        <source>log blocks %1/%2</source>
        <translation>Log-Blöcke %1/%2</translation>
    </message>
    <message>
        <source>ready</source>
        <translation>bereit</translation>
    </message>
    <message>
        <source>failed: %1</source>
        <translation>fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>grounded</source>
        <translation>am Boden</translation>
    </message>
    <message>
        <source>taking off</source>
        <translation>hebt ab</translation>
    </message>
    <message>
        <source>hovering</source>
        <translation>schwebt</translation>
    </message>
    <message>
        <source>moving</source>
        <translation>fliegt</translation>
    </message>
    <message>
        <source>landing</source>
        <translation>landet</translation>
    </message>
    <message>
        <source>touchdown</source>
        <translation>setzt auf</translation>
    </message>
    <message>
        <source>manual</source>
        <translation>manuell</translation>
    </message>
    <message>
        <source>trajectory</source>
        <translation>Trajektorie</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>gestoppt</translation>
    </message>
    <message>
        <source>grid</source>
        <translation>Raster</translation>
    </message>
    <message>
        <source>circle</source>
        <translation>Kreis</translation>
    </message>
    <message>
        <source>line</source>
        <translation>Linie</translation>
    </message>
</context>
<context>
    <name>ns::ui::ConsoleSession</name>
    <message>
        <source>Could not load the swarm file %1 (line %2, field &apos;%3&apos;): %4
Running the built-in simulated swarm instead.</source>
        <translation>Die Schwarmdatei %1 konnte nicht geladen werden (Zeile %2, Feld &apos;%3&apos;): %4
Stattdessen läuft der eingebaute simulierte Schwarm.</translation>
    </message>
    <message>
        <source>Could not load the swarm file %1: %2
Running the built-in simulated swarm instead.</source>
        <translation>Die Schwarmdatei %1 konnte nicht geladen werden: %2
Stattdessen läuft der eingebaute simulierte Schwarm.</translation>
    </message>
    <message>
        <source>Cannot open the Crazyradio for %1: %2</source>
        <translation>Crazyradio für %1 lässt sich nicht öffnen: %2</translation>
    </message>
    <message>
        <source>
If a Crazyradio is plugged in, check `lsusb` and the udev rule:
%1</source>
        <translation>
Wenn ein Crazyradio eingesteckt ist, `lsusb` und die udev-Regel prüfen:
%1</translation>
    </message>
    <message>
        <source>Cannot reach the swarm of %1: %2</source>
        <translation>Der Schwarm aus %1 ist nicht erreichbar: %2</translation>
    </message>
    <message>
        <source>
Simulating the roster&apos;s %1 vehicle(s) instead.</source>
        <translation>
Stattdessen werden die %1 Drohne(n) der Liste simuliert.</translation>
    </message>
    <message>
        <source>built-in simulated swarm, %1 vehicles</source>
        <translation>eingebauter simulierter Schwarm, %1 Drohnen</translation>
    </message>
    <message>
        <source>Motion capture (%1) is not running: %2</source>
        <translation>Motion Capture (%1) läuft nicht: %2</translation>
    </message>
    <message>
        <source>%1, %2 vehicles</source>
        <translation>%1, %2 Drohnen</translation>
    </message>
</context>
<context>
    <name>ns::ui::EventLogDock</name>
    <message>
        <source>Event log</source>
        <translation>Ereignisprotokoll</translation>
    </message>
    <message>
        <source>Console of %1</source>
        <translation>Konsole von %1</translation>
    </message>
</context>
<context>
    <name>ns::ui::EventLogModel</name>
    <message>
        <source>event</source>
        <translation>Ereignis</translation>
    </message>
    <message>
        <source>refusal</source>
        <translation>Ablehnung</translation>
    </message>
    <message>
        <source>console</source>
        <translation>Konsole</translation>
    </message>
    <message>
        <source>command result</source>
        <translation>Befehlsergebnis</translation>
    </message>
    <message>
        <source>t (s)</source>
        <translation>t (s)</translation>
    </message>
    <message>
        <source>Vehicle</source>
        <translation>Drohne</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>Art</translation>
    </message>
    <message>
        <source>Message</source>
        <translation>Meldung</translation>
    </message>
</context>
<context>
    <name>ns::ui::EventLogView</name>
    <message>
        <source>All vehicles</source>
        <translation>Alle Drohnen</translation>
    </message>
    <message>
        <source>All kinds</source>
        <translation>Alle Arten</translation>
    </message>
    <message>
        <source>Search</source>
        <translation>Suchen</translation>
    </message>
    <message>
        <source>Older entries dropped: %1 (the log keeps the newest %2).</source>
        <translation>Ältere Einträge verworfen: %1 (das Protokoll behält die neuesten %2).</translation>
    </message>
</context>
<context>
    <name>QPlatformTheme</name>
    <message>
        <source>OK</source>
        <translation>OK</translation>
    </message>
    <message>
        <source>Save</source>
        <translation>Speichern</translation>
    </message>
    <message>
        <source>Save All</source>
        <translation>Alles speichern</translation>
    </message>
    <message>
        <source>Open</source>
        <translation>Öffnen</translation>
    </message>
    <message>
        <source>&amp;Yes</source>
        <translation>&amp;Ja</translation>
    </message>
    <message>
        <source>Yes to &amp;All</source>
        <translation>Ja für &amp;alle</translation>
    </message>
    <message>
        <source>&amp;No</source>
        <translation>&amp;Nein</translation>
    </message>
    <message>
        <source>N&amp;o to All</source>
        <translation>Nei&amp;n für alle</translation>
    </message>
    <message>
        <source>Abort</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Retry</source>
        <translation>Wiederholen</translation>
    </message>
    <message>
        <source>Ignore</source>
        <translation>Ignorieren</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Schließen</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Discard</source>
        <translation>Verwerfen</translation>
    </message>
    <message>
        <source>Help</source>
        <translation>Hilfe</translation>
    </message>
    <message>
        <source>Apply</source>
        <translation>Anwenden</translation>
    </message>
    <message>
        <source>Reset</source>
        <translation>Zurücksetzen</translation>
    </message>
    <message>
        <source>Restore Defaults</source>
        <translation>Standardwerte wiederherstellen</translation>
    </message>
</context>
<context>
    <name>ns::ui::RecordedEventsDock</name>
    <message>
        <source>Events</source>
        <translation>Ereignisse</translation>
    </message>
</context>
<context>
    <name>ns::ui::SimFaultsMenu</name>
    <message>
        <source>&amp;Simulation</source>
        <translation>&amp;Simulation</translation>
    </message>
    <message>
        <source>&amp;Hide from the cameras for 0.5 s</source>
        <translation>Vor den Kameras &amp;verbergen (0,5 s)</translation>
    </message>
    <message>
        <source>Simulation: %1 vehicle(s) hidden from the cameras for 0.5 s</source>
        <translation>Simulation: %1 Fahrzeug(e) 0,5 s vor den Kameras verborgen</translation>
    </message>
    <message>
        <source>&amp;Cut the radio link</source>
        <translation>Funkverbindung &amp;trennen</translation>
    </message>
    <message>
        <source>Simulation: radio link of %1 vehicle(s) cut</source>
        <translation>Simulation: Funkverbindung von %1 Fahrzeug(en) getrennt</translation>
    </message>
    <message>
        <source>&amp;Restore the radio link</source>
        <translation>Funkverbindung &amp;wiederherstellen</translation>
    </message>
    <message>
        <source>Simulation: radio link of %1 vehicle(s) restored</source>
        <translation>Simulation: Funkverbindung von %1 Fahrzeug(en) wiederhergestellt</translation>
    </message>
</context>
<context>
    <name>ns::widgets</name>
    <message>
        <source>Attitude</source>
        <translation>Lage</translation>
    </message>
    <message>
        <source>Torque and torque disturbance</source>
        <translation>Moment und Momentstörung</translation>
    </message>
    <message>
        <source>thrust</source>
        <translation>Schub</translation>
    </message>
</context>
<context>
    <name>ns::ui::LogConfigDialog</name>
    <message>
        <source>Plot log variables</source>
        <translation>Log-Variablen darstellen</translation>
    </message>
    <message>
        <source>Search variables (name, unit or description)</source>
        <translation>Variablen suchen (Name, Einheit oder Beschreibung)</translation>
    </message>
    <message>
        <source>Variable</source>
        <translation>Variable</translation>
    </message>
    <message>
        <source>Type</source>
        <translation>Typ</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Einheit</translation>
    </message>
    <message>
        <source>Description</source>
        <translation>Beschreibung</translation>
    </message>
    <message>
        <source>%1 Hz</source>
        <translation>%1 Hz</translation>
    </message>
    <message>
        <source>Rate</source>
        <translation>Rate</translation>
    </message>
    <message>
        <source>Vehicles</source>
        <translation>Drohnen</translation>
    </message>
    <message>
        <source>Tick the variables to plot.</source>
        <translation>Die darzustellenden Variablen ankreuzen.</translation>
    </message>
    <message>
        <source>A variable is larger than a log block can carry.</source>
        <translation>Eine Variable ist größer, als ein Log-Block tragen kann.</translation>
    </message>
    <message>
        <source>Log blocks per vehicle: %1 (%2 variables at %3 Hz; vehicles: %4).</source>
        <translation>Log-Blöcke pro Drohne: %1 (%2 Variablen mit %3 Hz; Drohnen: %4).</translation>
    </message>
</context>
<context>
    <name>ns::ui::PlotDocks</name>
    <message>
        <source>Plot log variables</source>
        <translation>Log-Variablen darstellen</translation>
    </message>
    <message>
        <source>No vehicle has sent its log TOC yet: connect one first.</source>
        <translation>Noch keine Drohne hat ihr Log-Verzeichnis gesendet: zuerst eine verbinden.</translation>
    </message>
</context>
<context>
    <name>ns::ui::FormationDialog</name>
    <!-- roster, layout and dialogs (br-wtC1) -->
    <message numerus="yes">
        <source>Formation — %n vehicle(s)</source>
        <translation>
            <numerusform>Formation — %n Drohne</numerusform>
            <numerusform>Formation — %n Drohnen</numerusform>
        </translation>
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
        <source>Line</source>
        <translation>Linie</translation>
    </message>
    <message>
        <source>Shape</source>
        <translation>Form</translation>
    </message>
    <message>
        <source>Centre x (m)</source>
        <translation>Mitte x (m)</translation>
    </message>
    <message>
        <source>Centre y (m)</source>
        <translation>Mitte y (m)</translation>
    </message>
    <message>
        <source>Height (m)</source>
        <translation>Höhe (m)</translation>
    </message>
    <message>
        <source>Spacing (m)</source>
        <translation>Abstand (m)</translation>
    </message>
    <message>
        <source>Radius (m)</source>
        <translation>Radius (m)</translation>
    </message>
    <message>
        <source>as small as the spacing allows</source>
        <translation>so klein, wie der Abstand erlaubt</translation>
    </message>
    <message>
        <source>Rotation (°)</source>
        <translation>Drehung (°)</translation>
    </message>
    <message numerus="yes">
        <source>%n vehicle(s) on a circle, at least the spacing apart.</source>
        <translation>
            <numerusform>%n Drohne auf einem Kreis, mindestens den Abstand voneinander.</numerusform>
            <numerusform>%n Drohnen auf einem Kreis, mindestens den Abstand voneinander.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n vehicle(s), the spacing apart.</source>
        <translation>
            <numerusform>%n Drohne, den Abstand voneinander.</numerusform>
            <numerusform>%n Drohnen, den Abstand voneinander.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ns::ui::GoToDialog</name>
    <!-- roster, layout and dialogs (br-wtC1) -->
    <message>
        <source>Go to — %1</source>
        <translation>Anfliegen — %1</translation>
    </message>
    <message>
        <source>Relative: move by, from where each vehicle is</source>
        <translation>Relativ: verschieben um, von wo jede Drohne ist</translation>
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
    <message>
        <source>Turn to yaw (°)</source>
        <translation>Auf Gier drehen (°)</translation>
    </message>
    <message>
        <source>Turn by yaw (°)</source>
        <translation>Um Gier drehen (°)</translation>
    </message>
    <message numerus="yes">
        <source>Each of the %n vehicle(s) moves by the offset.</source>
        <translation>
            <numerusform>Die %n Drohne bewegt sich um den Versatz.</numerusform>
            <numerusform>Jede der %n Drohnen bewegt sich um den Versatz.</numerusform>
        </translation>
    </message>
    <message>
        <source>Absolute position in the mocap frame.</source>
        <translation>Absolute Position im Mocap-Koordinatensystem.</translation>
    </message>
</context>
<context>
    <name>ns::ui::MainWindow</name>
    <message>
        <source>Log variables…</source>
        <translation>Log-Variablen…</translation>
    </message>
</context>
<context>
    <name>ns::ui::LogViewerWindow</name>
    <message>
        <source>No series on the panels to export.</source>
        <translation>Keine Reihen in den Diagrammen zum Exportieren.</translation>
    </message>
    <!-- roster, layout and dialogs (br-wtC1) -->
    <message>
        <source>no vehicle for a go-to</source>
        <translation>keine Drohne zum Anfliegen</translation>
    </message>
    <message>
        <source>Commands go to: all %1</source>
        <translation>Befehle gehen an: alle %1</translation>
    </message>
    <message>
        <source>Nothing or every vehicle is selected: commands go to the whole swarm. Select rows (N, P, click) to narrow them.</source>
        <translation>Keine oder alle Drohnen ausgewählt: Befehle gehen an den ganzen Schwarm. Zeilen auswählen (N, P, Klick), um sie einzugrenzen.</translation>
    </message>
    <message>
        <source>Commands go to: %1 (%2 of %3)</source>
        <translation>Befehle gehen an: %1 (%2 von %3)</translation>
    </message>
</context>
<context>
    <name>ns::widgets</name>
    <!-- roster, layout and dialogs (br-wtC1) -->
    <message>
        <source>Roster settings not applied:</source>
        <translation>Nicht angewandte Einstellungen der Liste:</translation>
    </message>
    <message numerus="yes">
        <source>%n roster setting(s) not set — see tooltip</source>
        <translation>
            <numerusform>%n Einstellung der Liste nicht gesetzt — siehe Tooltip</numerusform>
            <numerusform>%n Einstellungen der Liste nicht gesetzt — siehe Tooltip</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ns::widgets::CalibrationWizard</name>
    <!-- roster, layout and dialogs (br-wtC1) -->
    <message>
        <source>q_bm [w, x, y, z] · angle</source>
        <translation>q_bm [w, x, y, z] · Winkel</translation>
    </message>
    <message>
        <source>q_bm [w, x, y, z]; roll %1, pitch %2, yaw %3</source>
        <translation>q_bm [w, x, y, z]; Rollen %1, Nicken %2, Gieren %3</translation>
    </message>
</context>
<context>
    <name>ns::widgets::ParamTreeModel</name>
    <!-- roster, layout and dialogs (br-wtC1) -->
    <message>
        <source>Set at connect by the roster's firmware_params (%1): %2</source>
        <translation>Beim Verbinden von den firmware_params der Liste gesetzt (%1): %2</translation>
    </message>
    <message>
        <source>Roster</source>
        <translation>Liste</translation>
    </message>
</context>
<context>
    <name>ns::widgets::SwarmTableModel</name>
    <!-- roster, layout and dialogs (br-wtC1) -->
    <message>
        <source>Connect failed: %1</source>
        <translation>Verbinden fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>Battery warning at %1 V, critical at %2 V (roster)</source>
        <translation>Akku: Warnung bei %1 V, kritisch bei %2 V (Liste)</translation>
    </message>
</context>
<context>
    <name>ns::ui::RosterTableModel</name>
    <!-- roster, layout and dialogs (br-wtC1) -->
    <message>
        <source>From the file</source>
        <translation>Aus der Datei</translation>
    </message>
    <message>
        <source>battery %1 / %2 V</source>
        <translation>Akku %1 / %2 V</translation>
    </message>
    <message numerus="yes">
        <source>%n firmware_params</source>
        <translation>
            <numerusform>%n firmware_params</numerusform>
            <numerusform>%n firmware_params</numerusform>
        </translation>
    </message>
    <message>
        <source>Set by the file (all &lt; robot type &lt; robot); written at connect, kept on save:</source>
        <translation>Von der Datei gesetzt (all &lt; Robotertyp &lt; Roboter); beim Verbinden geschrieben, beim Speichern behalten:</translation>
    </message>
</context>
<context>
    <name>ns::ui::ConsoleSession</name>
    <message>
        <source>Only a real swarm&apos;s motion capture can be changed.</source>
        <translation>Nur die Motion Capture eines echten Schwarms lässt sich ändern.</translation>
    </message>
    <message>
        <source>Cannot replay %1: %2
Running the built-in simulated swarm instead.</source>
        <translation>%1 lässt sich nicht abspielen: %2
Stattdessen läuft der eingebaute simulierte Schwarm.</translation>
    </message>
    <message>
        <source>Replaying the motion capture of %1: the poses are from a recording. No radio is open, nothing is sent to the vehicles, and take-off is refused.</source>
        <translation>Die Motion Capture von %1 wird abgespielt: Die Posen stammen aus einer Aufzeichnung. Kein Funk ist offen, an die Fahrzeuge wird nichts gesendet, und der Start wird verweigert.</translation>
    </message>
    <message>
        <source>replay of %1, %2 vehicles (poses from a recording)</source>
        <translation>Wiedergabe von %1, %2 Fahrzeuge (Posen aus einer Aufzeichnung)</translation>
    </message>
</context>
<context>
    <name>ns::ui::ReplayOptions</name>
    <message>
        <source>Replay the motion capture of a flight log into the console, at its recorded pace: the log&apos;s vehicles (or --roster&apos;s), no radio, nothing flies.</source>
        <translation>Spielt die Motion Capture eines Flugprotokolls im aufgezeichneten Tempo in die Konsole: die Fahrzeuge des Protokolls (oder von --roster), kein Funk, nichts fliegt.</translation>
    </message>
    <message>
        <source>With --mocap-replay: times the recorded pace (0.01..100, default 1).</source>
        <translation>Mit --mocap-replay: das Vielfache des aufgezeichneten Tempos (0.01..100, Standard 1).</translation>
    </message>
</context>
<context>
    <name>EngineMessage</name>
    <message>
        <source>firmware_params not set: %1</source>
        <translation>firmware_params nicht gesetzt: %1</translation>
    </message>
    <message>
        <source>firmware_params: %1 set from the roster</source>
        <translation>firmware_params: %1 aus dem Roster gesetzt</translation>
    </message>
</context>
<context>
    <name>ns::widgets</name>
    <message>
        <source>pose lost — descending blind; reboot (R) after</source>
        <translation>Pose verloren — sinkt blind; danach Neustart (R)</translation>
    </message>
</context>
<context>
    <name>EngineMessage</name>
    <message>
        <source>replay: poses are from a recording; nothing is sent to the vehicles</source>
        <translation>Wiedergabe: Die Posen stammen aus einer Aufzeichnung; an die Fahrzeuge wird nichts gesendet</translation>
    </message>
</context>
<context>
    <name>ns::ui::MocapSettingsDialog</name>
    <message>
        <source>%1: &apos;%2&apos; is not an IPv4 address like 192.168.1.10 (no host names)</source>
        <translation>%1: „%2“ ist keine IPv4-Adresse wie 192.168.1.10 (keine Hostnamen)</translation>
    </message>
    <message>
        <source>Server address</source>
        <translation>Serveradresse</translation>
    </message>
    <message>
        <source>Local interface</source>
        <translation>Lokale Schnittstelle</translation>
    </message>
    <message>
        <source>Multicast group</source>
        <translation>Multicast-Gruppe</translation>
    </message>
    <message>
        <source>Multicast group: %1 is not a multicast address (224.0.0.0 to 239.255.255.255)</source>
        <translation>Multicast-Gruppe: %1 ist keine Multicast-Adresse (224.0.0.0 bis 239.255.255.255)</translation>
    </message>
    <message>
        <source>The command and data ports must differ (Motive: 1510 and 1511)</source>
        <translation>Befehls- und Datenport müssen sich unterscheiden (Motive: 1510 und 1511)</translation>
    </message>
    <message>
        <source>Length unit: the scale must be above 0 and at most 1000</source>
        <translation>Längeneinheit: Der Maßstab muss über 0 und höchstens 1000 sein</translation>
    </message>
    <message>
        <source>Motion capture</source>
        <translation>Motion Capture</translation>
    </message>
    <message>
        <source>NatNet (OptiTrack Motive)</source>
        <translation>NatNet (OptiTrack Motive)</translation>
    </message>
    <message>
        <source>VRPN (Vicon Tracker, Qualisys QTM, Motive)</source>
        <translation>VRPN (Vicon Tracker, Qualisys QTM, Motive)</translation>
    </message>
    <message>
        <source>Multicast</source>
        <translation>Multicast</translation>
    </message>
    <message>
        <source>Unicast</source>
        <translation>Unicast</translation>
    </message>
    <message>
        <source>Z up</source>
        <translation>Z oben</translation>
    </message>
    <message>
        <source>Y up (Motive&apos;s default)</source>
        <translation>Y oben (Standard in Motive)</translation>
    </message>
    <message>
        <source>metres</source>
        <translation>Meter</translation>
    </message>
    <message>
        <source>centimetres</source>
        <translation>Zentimeter</translation>
    </message>
    <message>
        <source>millimetres</source>
        <translation>Millimeter</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>Quelle</translation>
    </message>
    <message>
        <source>Transmission</source>
        <translation>Übertragung</translation>
    </message>
    <message>
        <source>Command port</source>
        <translation>Befehlsport</translation>
    </message>
    <message>
        <source>Data port</source>
        <translation>Datenport</translation>
    </message>
    <message>
        <source>Up axis</source>
        <translation>Hochachse</translation>
    </message>
    <message>
        <source>Length unit</source>
        <translation>Längeneinheit</translation>
    </message>
    <message>
        <source>VRPN port</source>
        <translation>VRPN-Port</translation>
    </message>
    <message>
        <source>Apply</source>
        <translation>Anwenden</translation>
    </message>
    <message>
        <source>Save to roster</source>
        <translation>In die Schwarmdatei speichern</translation>
    </message>
    <message>
        <source>× %1 (the roster&apos;s scale)</source>
        <translation>× %1 (Maßstab der Schwarmdatei)</translation>
    </message>
    <message>
        <source>From %1 and the command line.</source>
        <translation>Aus %1 und der Befehlszeile.</translation>
    </message>
    <message>
        <source>The poses are replayed from a recording: there is no motion capture to set.</source>
        <translation>Die Posen werden aus einer Aufzeichnung abgespielt: Es gibt keine Motion Capture einzustellen.</translation>
    </message>
    <message>
        <source>The built-in simulated swarm gets its poses from the simulator: nothing to set here. Start nanoswarm with --roster FILE to use a lab&apos;s motion capture.</source>
        <translation>Der eingebaute simulierte Schwarm bekommt seine Posen vom Simulator: Hier ist nichts einzustellen. Für die Motion Capture eines Labors nanoswarm mit --roster DATEI starten.</translation>
    </message>
    <message>
        <source>Motion capture restarted.</source>
        <translation>Motion Capture neu gestartet.</translation>
    </message>
    <message>
        <source>Not saved: %1</source>
        <translation>Nicht gespeichert: %1</translation>
    </message>
    <message>
        <source>Saved to the motion_capture section of %1.</source>
        <translation>Im Abschnitt motion_capture von %1 gespeichert.</translation>
    </message>
    <message>
        <source>No motion capture source.</source>
        <translation>Keine Motion-Capture-Quelle.</translation>
    </message>
    <message>
        <source>%1: %2 Hz, %3 frames</source>
        <translation>%1: %2 Hz, %3 Bilder</translation>
    </message>
    <message>
        <source> (stopped)</source>
        <translation> (angehalten)</translation>
    </message>
    <message>
        <source>&amp;Motion capture…</source>
        <translation>&amp;Motion Capture…</translation>
    </message>
</context>
<context>
    <name>ns::ui::MainWindow</name>
    <message>
        <source>no vehicle for a go-to</source>
        <translation>kein Fahrzeug für eine Zielbewegung</translation>
    </message>
    <message>
        <source>Commands go to: all %1</source>
        <translation>Befehle gehen an: alle %1</translation>
    </message>
    <message>
        <source>Nothing or every vehicle is selected: commands go to the whole swarm. Select rows (N, P, click) to narrow them.</source>
        <translation>Kein oder jedes Fahrzeug ausgewählt: Befehle gehen an den ganzen Schwarm. Zeilen auswählen (N, P, Klick), um sie einzugrenzen.</translation>
    </message>
    <message>
        <source>Commands go to: %1 (%2 of %3)</source>
        <translation>Befehle gehen an: %1 (%2 von %3)</translation>
    </message>
</context>
</TS>
