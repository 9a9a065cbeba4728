<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="sk" sourcelanguage="en">
<context>
    <name>QObject</name>
    <message>
        <source>Parameters</source>
        <translation>Parametre</translation>
    </message>
    <message>
        <source>Tuning</source>
        <translation>Ladenie</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Crazyflie swarm ground station</source>
        <translation>Pozemná stanica pre roj Crazyflie</translation>
    </message>
    <message>
        <source>Swarm file (Crazyswarm crazyflies.yaml).</source>
        <translation>Súbor roja (Crazyswarm crazyflies.yaml).</translation>
    </message>
    <message>
        <source>Run N simulated vehicles (default 4).</source>
        <translation>Simulovať N dronov (predvolene 4).</translation>
    </message>
    <message>
        <source>Motive PC&apos;s IPv4 address (with --roster; default the roster&apos;s motion_capture.hostname, else 127.0.0.1).</source>
        <translation>IPv4 adresa počítača s Motive (s --roster; predvolene motion_capture.hostname zo súboru roja, inak 127.0.0.1).</translation>
    </message>
    <message>
        <source>This machine&apos;s IPv4 address on the mocap network.</source>
        <translation>IPv4 adresa tohto počítača v sieti snímania pohybu.</translation>
    </message>
    <message>
        <source>Motive streams unicast (default: multicast).</source>
        <translation>Motive vysiela unicastom (predvolene: multicast).</translation>
    </message>
    <message>
        <source>Motive&apos;s streaming Up Axis: y or z (default z).</source>
        <translation>Os Up Axis streamovania v Motive: y alebo z (predvolene z).</translation>
    </message>
</context>
<context>
    <name>ns::widgets</name>
    <message>
        <source>locked</source>
        <translation>zamknutý</translation>
    </message>
    <message>
        <source>crashed</source>
        <translation>havarovaný</translation>
    </message>
    <message>
        <source>tumbled</source>
        <translation>prevrátený</translation>
    </message>
    <message>
        <source>armed</source>
        <translation>odistený</translation>
    </message>
    <message>
        <source>flying</source>
        <translation>letí</translation>
    </message>
    <message>
        <source>can fly</source>
        <translation>môže letieť</translation>
    </message>
    <message>
        <source>can be armed</source>
        <translation>možno odistiť</translation>
    </message>
    <message>
        <source>not ready</source>
        <translation>nepripravený</translation>
    </message>
    <message>
        <source>link lost — landing; press C to reconnect</source>
        <translation>spojenie stratené — pristáva; stlačte C na opätovné pripojenie</translation>
    </message>
    <message>
        <source>link lost — check power and radio, press C</source>
        <translation>spojenie stratené — skontrolujte napájanie a rádio, stlačte C</translation>
    </message>
    <message>
        <source>locked — reboot (R)</source>
        <translation>zamknutý — reštartujte (R)</translation>
    </message>
    <message>
        <source>e-stopped — reset before flying</source>
        <translation>núdzovo zastavený — pred letom resetujte</translation>
    </message>
    <message>
        <source>crashed — recover or reboot</source>
        <translation>havarovaný — obnovte alebo reštartujte</translation>
    </message>
    <message>
        <source>tumbled — set it upright</source>
        <translation>prevrátený — postavte ho na nohy</translation>
    </message>
    <message>
        <source>battery empty — land now</source>
        <translation>batéria vybitá — ihneď pristaňte</translation>
    </message>
    <message>
        <source>battery empty — replace</source>
        <translation>batéria vybitá — vymeňte ju</translation>
    </message>
    <message>
        <source>mocap lost — landing</source>
        <translation>mocap stratený — pristáva</translation>
    </message>
    <message>
        <source>no mocap — check markers and cameras</source>
        <translation>žiadny mocap — skontrolujte značky a kamery</translation>
    </message>
    <message>
        <source>battery low — land</source>
        <translation>batéria slabá — pristaňte</translation>
    </message>
    <message>
        <source>battery low — charge</source>
        <translation>batéria slabá — nabite ju</translation>
    </message>
    <message>
        <source>weak link — check radio and channel</source>
        <translation>slabé spojenie — skontrolujte rádio a kanál</translation>
    </message>
    <message>
        <source>high latency — fewer vehicles per radio</source>
        <translation>vysoké oneskorenie — menej dronov na jedno rádio</translation>
    </message>
    <message>
        <source>mocap stale — check cameras</source>
        <translation>mocap zastaraný — skontrolujte kamery</translation>
    </message>
    <message>
        <source>connecting…</source>
        <translation>pripája sa…</translation>
    </message>
    <message>
        <source>not connected — connect</source>
        <translation>nepripojený — pripojte ho</translation>
    </message>
    <message>
        <source>collision — backing off</source>
        <translation>kolízia — uhýba</translation>
    </message>
    <message>
        <source>taking off</source>
        <translation>vzlieta</translation>
    </message>
    <message>
        <source>landing</source>
        <translation>pristáva</translation>
    </message>
    <message>
        <source>no position — check mocap rigid body</source>
        <translation>žiadna poloha — skontrolujte tuhé teleso v mocape</translation>
    </message>
    <message>
        <source>ready — take off</source>
        <translation>pripravený — vzlietnite</translation>
    </message>
    <message>
        <source>Attitude, torque, disturbance</source>
        <translation>Orientácia, moment, porucha</translation>
    </message>
    <message>
        <source>Position</source>
        <translation>Poloha</translation>
    </message>
    <message>
        <source>Force and force disturbance</source>
        <translation>Sila a silová porucha</translation>
    </message>
    <message>
        <source>x-y track</source>
        <translation>Dráha x-y</translation>
    </message>
    <message>
        <source>Plot</source>
        <translation>Graf</translation>
    </message>
    <message>
        <source>attitude</source>
        <translation>orientácia</translation>
    </message>
    <message>
        <source>torque</source>
        <translation>moment</translation>
    </message>
    <message>
        <source>position</source>
        <translation>poloha</translation>
    </message>
    <message>
        <source>force</source>
        <translation>sila</translation>
    </message>
    <message>
        <source>Idle</source>
        <translation>Nečinný</translation>
    </message>
    <message>
        <source>TakingOff</source>
        <translation>Vzlieta</translation>
    </message>
    <message>
        <source>Flying</source>
        <translation>Letí</translation>
    </message>
    <message>
        <source>CollisionReaction</source>
        <translation>Reakcia na kolíziu</translation>
    </message>
    <message>
        <source>Landing</source>
        <translation>Pristáva</translation>
    </message>
    <message>
        <source>Landed</source>
        <translation>Pristál</translation>
    </message>
    <message>
        <source>Emergency</source>
        <translation>Núdzový stav</translation>
    </message>
    <message>
        <source>?</source>
        <translation>?</translation>
    </message>
    <message>
        <source>on the ground</source>
        <translation>na zemi</translation>
    </message>
    <message>
        <source>hovering</source>
        <translation>visí vo vzduchu</translation>
    </message>
    <message>
        <source>moving</source>
        <translation>presúva sa</translation>
    </message>
    <message>
        <source>touching down</source>
        <translation>dosadá</translation>
    </message>
    <message>
        <source>manual</source>
        <translation>ručne</translation>
    </message>
    <message>
        <source>e-stopped</source>
        <translation>núdzovo zastavený</translation>
    </message>
    <message>
        <source>link lost</source>
        <translation>spojenie stratené</translation>
    </message>
    <message>
        <source>station: %1</source>
        <translation>stanica: %1</translation>
    </message>
    <message>
        <source>connect failed — %1; press C to retry</source>
        <translation>pripojenie zlyhalo — %1; stlačte C pre nový pokus</translation>
    </message>
    <message>
        <source>no setpoints — landing on its own</source>
        <translation>žiadne žiadané hodnoty — pristáva sám</translation>
    </message>
    <message>
        <source>no setpoints — holding, then landing</source>
        <translation>žiadne žiadané hodnoty — drží polohu, potom pristane</translation>
    </message>
    <message>
        <source>connecting: %1</source>
        <translation>pripája sa: %1</translation>
    </message>
    <message>
        <source>manual — flown by the gamepad</source>
        <translation>ručne — riadený gamepadom</translation>
    </message>
    <message>
        <source>flying on its own — land or e-stop</source>
        <translation>letí sám — pristaňte alebo použite E-STOP</translation>
    </message>
    <message>
        <source>no reports for %1 s — press C to reconnect</source>
        <translation>žiadne hlásenia %1 s — stlačte C na opätovné pripojenie</translation>
    </message>
    <message>
        <source>e-stopped — reboot (R) to fly again</source>
        <translation>núdzovo zastavený — reštartujte (R), aby mohol znova letieť</translation>
    </message>
    <message>
        <source>rebooting…</source>
        <translation>reštartuje sa…</translation>
    </message>
</context>
<context>
    <name>ns::widgets::AxisMonitorView</name>
    <message>
        <source>no gamepad</source>
        <translation>žiadny gamepad</translation>
    </message>
    <message>
        <source>Buttons (bold: bound to an action)</source>
        <translation>Tlačidlá (tučné: priradené akcii)</translation>
    </message>
</context>
<context>
    <name>ns::widgets::ButtonLights</name>
    <message>
        <source>%1: not bound</source>
        <translation>%1: nepriradené</translation>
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
        <translation>Zarovnanie súradnicovej sústavy motion capture s gravitáciou. Položte drony nehybne na podlahu. Sprievodca zaznamená ich akcelerometre, nechá ich vzlietnuť, otočí ich o pol otáčky, nechá ich pristáť a zaznamená znova: dve orientácie oddelia náklon sústavy od vlastných odchýlok každého dronu.</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Spustiť</translation>
    </message>
    <message>
        <source>Vehicle</source>
        <translation>Dron</translation>
    </message>
    <message>
        <source>q_bm</source>
        <translation>q_bm</translation>
    </message>
    <message>
        <source>Change</source>
        <translation>Zmena</translation>
    </message>
    <message>
        <source>Residual</source>
        <translation>Rezíduum</translation>
    </message>
    <message>
        <source>Confidence (1σ)</source>
        <translation>Spoľahlivosť (1σ)</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Stav</translation>
    </message>
    <message>
        <source>Accept</source>
        <translation>Prijať</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Zavrieť</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Zrušiť</translation>
    </message>
    <message>
        <source>No vehicle selected: select the vehicles to calibrate in the swarm table.</source>
        <translation>Nie je vybraný žiadny dron: vyberte drony na kalibráciu v tabuľke roja.</translation>
    </message>
    <message>
        <source>Vehicles: %1</source>
        <translation>Drony: %1</translation>
    </message>
    <message>
        <source>Starting the IMU telemetry…</source>
        <translation>Spúšťa sa telemetria IMU…</translation>
    </message>
    <message>
        <source>Recording the vehicles standing still — do not touch them.</source>
        <translation>Zaznamenávajú sa drony v pokoji — nedotýkajte sa ich.</translation>
    </message>
    <message>
        <source>Taking off.</source>
        <translation>Vzlet.</translation>
    </message>
    <message>
        <source>Landing.</source>
        <translation>Pristátie.</translation>
    </message>
    <message>
        <source>Waiting for the vehicles to settle.</source>
        <translation>Čaká sa, kým sa drony upokoja.</translation>
    </message>
    <message>
        <source>Recording them still at the new heading — do not touch them.</source>
        <translation>Zaznamenávajú sa v pokoji v novej orientácii — nedotýkajte sa ich.</translation>
    </message>
    <message>
        <source>Live residual: %1</source>
        <translation>Aktuálne rezíduum: %1</translation>
    </message>
    <message>
        <source>Live residual: —</source>
        <translation>Aktuálne rezíduum: —</translation>
    </message>
    <message>
        <source>%1 IMU samples, %2 mocap frames</source>
        <translation>vzorky IMU: %1, snímky mocap: %2</translation>
    </message>
    <message>
        <source>OK</source>
        <translation>OK</translation>
    </message>
    <message>
        <source>Not usable: %1</source>
        <translation>Nepoužiteľné: %1</translation>
    </message>
    <message>
        <source>The mocap frame was not estimated.</source>
        <translation>Sústava mocap nebola odhadnutá.</translation>
    </message>
    <message>
        <source>Mocap frame tilt against gravity: %1 ± %2 (observability %3 %, residual %4).</source>
        <translation>Náklon sústavy mocap voči gravitácii: %1 ± %2 (pozorovateľnosť %3 %, rezíduum %4).</translation>
    </message>
    <message>
        <source>The calibration stopped: %1</source>
        <translation>Kalibrácia sa zastavila: %1</translation>
    </message>
    <message>
        <source>Calibration applied.</source>
        <translation>Kalibrácia použitá.</translation>
    </message>
    <message>
        <source>Calibration applied. %1</source>
        <translation>Kalibrácia použitá. %1</translation>
    </message>
    <message>
        <source>Applying the calibration failed: %1</source>
        <translation>Použitie kalibrácie zlyhalo: %1</translation>
    </message>
    <message>
        <source>Marker calibration (q_bm). Place each vehicle level on the floor, at least 1 m from obstacles, with room for 0.5 m moves in x and y. The wizard records the vehicles standing still, takes them off, rocks them briskly back and forth (tilting them about 15°) and turns them for about half a minute, lands them facing the other way and records them still again. Keep the area clear; Cancel lands them at any time.</source>
        <translation>Kalibrácia značiek (q_bm). Položte každý dron vodorovne na podlahu, aspoň 1 m od prekážok, s miestom na pohyb o 0.5 m v x a y. Sprievodca zaznamená drony v pokoji, nechá ich vzlietnuť, asi pol minúty ich svižne kolíše tam a späť (náklon asi 15°) a otáča, nechá ich pristáť otočené opačne a znova ich zaznamená v pokoji. Priestor udržujte voľný; Zrušiť ich kedykoľvek nechá pristáť.</translation>
    </message>
    <message>
        <source>Rocking and turning the vehicles.</source>
        <translation>Drony sa kolíšu a otáčajú.</translation>
    </message>
</context>
<context>
    <name>ns::widgets::ChannelTree</name>
    <message>
        <source>Filter channels</source>
        <translation>Filtrovať kanály</translation>
    </message>
    <message>
        <source>Channel</source>
        <translation>Kanál</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Jednotka</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>Druh</translation>
    </message>
    <message>
        <source>vehicle %1</source>
        <translation>dron %1</translation>
    </message>
</context>
<context>
    <name>ns::widgets::LogPlotPanel</name>
    <message>
        <source>time [s]</source>
        <translation>čas [s]</translation>
    </message>
    <message>
        <source>Series</source>
        <translation>Rad</translation>
    </message>
    <message>
        <source>At cursor</source>
        <translation>Pri kurzore</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Jednotka</translation>
    </message>
    <message>
        <source>Scale</source>
        <translation>Mierka</translation>
    </message>
    <message>
        <source>Offset</source>
        <translation>Posun</translation>
    </message>
</context>
<context>
    <name>ns::widgets::LogStatsView</name>
    <message>
        <source>Series</source>
        <translation>Rad</translation>
    </message>
    <message>
        <source>n</source>
        <translation>n</translation>
    </message>
    <message>
        <source>Mean</source>
        <translation>Priemer</translation>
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
        <translation>Priebeh A</translation>
    </message>
    <message>
        <source>Trace B</source>
        <translation>Priebeh B</translation>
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
        <translation>%1 (%2 párov)</translation>
    </message>
    <message>
        <source>— (the traces do not overlap)</source>
        <translation>— (priebehy sa neprekrývajú)</translation>
    </message>
    <message>
        <source>Statistics follow the visible range.</source>
        <translation>Štatistiky sledujú viditeľný rozsah.</translation>
    </message>
    <message>
        <source>%1 s … %2 s (updating…)</source>
        <translation>%1 s … %2 s (aktualizuje sa…)</translation>
    </message>
    <message>
        <source>Updating…</source>
        <translation>Aktualizuje sa…</translation>
    </message>
</context>
<context>
    <name>ns::widgets::LogViewerWidget</name>
    <message>
        <source>Not in this recording: %1</source>
        <translation>V tomto zázname nie je: %1</translation>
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
        <translation>Gamepad riadi</translation>
    </message>
    <message>
        <source>Gamepad target vehicle</source>
        <translation>Dron riadený gamepadom</translation>
    </message>
    <message>
        <source>manual off</source>
        <translation>ručné riadenie vypnuté</translation>
    </message>
    <message>
        <source>no vehicle</source>
        <translation>žiadny dron</translation>
    </message>
</context>
<context>
    <name>ns::widgets::MappingEditorView</name>
    <message>
        <source>Bind…</source>
        <translation>Priradiť…</translation>
    </message>
    <message>
        <source>Then press a button or move an axis on the gamepad</source>
        <translation>Potom stlačte tlačidlo alebo pohnite osou na gamepade</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>Zrušiť priradenie</translation>
    </message>
    <message>
        <source>Defaults</source>
        <translation>Predvolené</translation>
    </message>
    <message>
        <source>Reload</source>
        <translation>Znovu načítať</translation>
    </message>
    <message>
        <source>Save</source>
        <translation>Uložiť</translation>
    </message>
    <message>
        <source>Select an action first, then Bind.</source>
        <translation>Najprv vyberte akciu, potom Priradiť.</translation>
    </message>
    <message>
        <source>Press a button or move an axis on the gamepad for “%1”… (Cancel stops; the e-stop button stays the e-stop)</source>
        <translation>Stlačte tlačidlo alebo pohnite osou na gamepade pre „%1“… (Zrušiť zastaví; tlačidlo E-STOP zostáva E-STOP)</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Zrušiť</translation>
    </message>
</context>
<context>
    <name>ns::widgets::ParamBrowser</name>
    <message>
        <source>Read all</source>
        <translation>Načítať všetko</translation>
    </message>
    <message>
        <source>Filter (e.g. posCtl or kp)</source>
        <translation>Filter (napr. posCtl alebo kp)</translation>
    </message>
    <message>
        <source>Read every parameter from the vehicle</source>
        <translation>Načítať všetky parametre z dronu</translation>
    </message>
    <message>
        <source>No vehicle</source>
        <translation>Žiadny dron</translation>
    </message>
</context>
<context>
    <name>ns::widgets::ParamTreeModel</name>
    <message>
        <source>read-only</source>
        <translation>len na čítanie</translation>
    </message>
    <message>
        <source>read/write</source>
        <translation>čítanie/zápis</translation>
    </message>
    <message>
        <source>%1 (%2%3), limits %4 … %5%6</source>
        <translation>%1 (%2%3), rozsah %4 … %5%6</translation>
    </message>
    <message>
        <source>, read-only</source>
        <translation>, len na čítanie</translation>
    </message>
    <message>
        <source>%1 is read-only</source>
        <translation>%1 je len na čítanie</translation>
    </message>
    <message>
        <source>%1: not a number</source>
        <translation>%1: nie je číslo</translation>
    </message>
    <message>
        <source>%1 takes whole numbers only</source>
        <translation>%1 prijíma len celé čísla</translation>
    </message>
    <message>
        <source>%1: %2 is outside %3 … %4</source>
        <translation>%1: %2 je mimo %3 … %4</translation>
    </message>
    <message>
        <source>Parameter</source>
        <translation>Parameter</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Hodnota</translation>
    </message>
    <message>
        <source>Default</source>
        <translation>Predvolená</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Jednotka</translation>
    </message>
    <message>
        <source>Type</source>
        <translation>Typ</translation>
    </message>
    <message>
        <source>Access</source>
        <translation>Prístup</translation>
    </message>
</context>
<context>
    <name>ns::widgets::PlotPanel</name>
    <message>
        <source>Pause</source>
        <translation>Pozastaviť</translation>
    </message>
    <message>
        <source>Freeze the plot; samples keep being recorded</source>
        <translation>Zmrazí graf; vzorky sa naďalej zaznamenávajú</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>Vymazať</translation>
    </message>
    <message>
        <source>Show only samples that arrive from now on</source>
        <translation>Zobrazovať len vzorky prijaté odteraz</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>Time window</source>
        <translation>Časové okno</translation>
    </message>
    <message>
        <source>Auto y</source>
        <translation>Auto y</translation>
    </message>
    <message>
        <source>time relative to newest sample [s]</source>
        <translation>čas voči najnovšej vzorke [s]</translation>
    </message>
</context>
<context>
    <name>ns::widgets::StepPlot</name>
    <message>
        <source>Run a step test to see the response</source>
        <translation>Spustite skokový test a uvidíte odozvu</translation>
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
        <translation>Spustiť skokový test</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Zrušiť</translation>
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
        <translation>Ako dlho sa drží skoková žiadaná hodnota a potom pôvodná</translation>
    </message>
    <message>
        <source>Step the hovering vehicle&apos;s setpoint on the axis, hold, and step back</source>
        <translation>Skokovo zmeniť žiadanú hodnotu visiaceho dronu na osi, podržať a vrátiť späť</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>Skok</translation>
    </message>
    <message>
        <source>Step back</source>
        <translation>Skok späť</translation>
    </message>
    <message>
        <source>Rise time 10–90 %</source>
        <translation>Doba nábehu 10–90 %</translation>
    </message>
    <message>
        <source>Overshoot</source>
        <translation>Prekmit</translation>
    </message>
    <message>
        <source>Settling time</source>
        <translation>Doba ustálenia</translation>
    </message>
    <message>
        <source>RMSE</source>
        <translation>RMSE</translation>
    </message>
    <message>
        <source>Axis</source>
        <translation>Os</translation>
    </message>
    <message>
        <source>Amplitude</source>
        <translation>Amplitúda</translation>
    </message>
    <message>
        <source>Hold</source>
        <translation>Držanie</translation>
    </message>
    <message>
        <source>Step test on %1 running…</source>
        <translation>Skokový test na %1 prebieha…</translation>
    </message>
    <message>
        <source>Select one flying vehicle.</source>
        <translation>Vyberte jeden letiaci dron.</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>not reached</source>
        <translation>nedosiahnuté</translation>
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
        <translation>neustálené (±%1 cm)</translation>
    </message>
    <message>
        <source>%1 cm</source>
        <translation>%1 cm</translation>
    </message>
    <message>
        <source>%1: %2 m step on %3 done.</source>
        <translation>%1: skok %2 m na osi %3 hotový.</translation>
    </message>
    <message>
        <source>%1: step test: %2</source>
        <translation>%1: skokový test: %2</translation>
    </message>
</context>
<context>
    <name>ns::widgets::SwarmTableModel</name>
    <message>
        <source>armed</source>
        <translation>odistený</translation>
    </message>
    <message>
        <source>disarmed</source>
        <translation>zaistený</translation>
    </message>
    <message>
        <source>Vehicle</source>
        <translation>Dron</translation>
    </message>
    <message>
        <source>State</source>
        <translation>Stav</translation>
    </message>
    <message>
        <source>What to do</source>
        <translation>Čo robiť</translation>
    </message>
    <message>
        <source>Battery</source>
        <translation>Batéria</translation>
    </message>
    <message>
        <source>Link</source>
        <translation>Spojenie</translation>
    </message>
    <message>
        <source>Latency</source>
        <translation>Oneskorenie</translation>
    </message>
    <message>
        <source>Mocap age</source>
        <translation>Vek mocapu</translation>
    </message>
    <message>
        <source>Armed</source>
        <translation>Odistený</translation>
    </message>
    <message>
        <source>Position</source>
        <translation>Poloha</translation>
    </message>
    <message>
        <source>disconnected</source>
        <translation>odpojený</translation>
    </message>
    <message>
        <source>connecting</source>
        <translation>pripája sa</translation>
    </message>
    <message>
        <source>connected</source>
        <translation>pripojený</translation>
    </message>
    <message>
        <source>lost</source>
        <translation>stratený</translation>
    </message>
</context>
<context>
    <name>ns::widgets::TuningPanel</name>
    <message>
        <source>Attitude</source>
        <translation>Orientácia</translation>
    </message>
    <message>
        <source>K_p</source>
        <translation>K_p</translation>
    </message>
    <message>
        <source>Attitude stiffness (eq. 10)</source>
        <translation>Tuhosť orientácie (rov. 10)</translation>
    </message>
    <message>
        <source>K_d</source>
        <translation>K_d</translation>
    </message>
    <message>
        <source>Attitude damping (eq. 10)</source>
        <translation>Tlmenie orientácie (rov. 10)</translation>
    </message>
    <message>
        <source>K_DO,a</source>
        <translation>K_DO,a</translation>
    </message>
    <message>
        <source>Torque observer gain (eq. 11–12)</source>
        <translation>Zosilnenie pozorovateľa momentu (rov. 11–12)</translation>
    </message>
    <message>
        <source>Prefilter ω²</source>
        <translation>Predfilter ω²</translation>
    </message>
    <message>
        <source>Quaternion prefilter stiffness, α of eq. 7–9</source>
        <translation>Tuhosť predfiltra kvaterniónu, α z rov. 7–9</translation>
    </message>
    <message>
        <source>Prefilter 2ζω</source>
        <translation>Predfilter 2ζω</translation>
    </message>
    <message>
        <source>Quaternion prefilter damping, α of eq. 7–9</source>
        <translation>Tlmenie predfiltra kvaterniónu, α z rov. 7–9</translation>
    </message>
    <message>
        <source>Position</source>
        <translation>Poloha</translation>
    </message>
    <message>
        <source>Position stiffness (eq. 19)</source>
        <translation>Tuhosť polohy (rov. 19)</translation>
    </message>
    <message>
        <source>Position damping (eq. 19)</source>
        <translation>Tlmenie polohy (rov. 19)</translation>
    </message>
    <message>
        <source>K_DO,p</source>
        <translation>K_DO,p</translation>
    </message>
    <message>
        <source>Force observer gain (eq. 22–24)</source>
        <translation>Zosilnenie pozorovateľa sily (rov. 22–24)</translation>
    </message>
    <message>
        <source>Λ setpoint</source>
        <translation>Λ žiadanej hodnoty</translation>
    </message>
    <message>
        <source>Third-order setpoint filter (eq. 18)</source>
        <translation>Filter žiadanej hodnoty 3. rádu (rov. 18)</translation>
    </message>
    <message>
        <source>Λ measurement</source>
        <translation>Λ merania</translation>
    </message>
    <message>
        <source>Third-order measurement filter (eq. 18)</source>
        <translation>Filter merania 3. rádu (rov. 18)</translation>
    </message>
    <message>
        <source>Detection</source>
        <translation>Detekcia</translation>
    </message>
    <message>
        <source>Landing threshold</source>
        <translation>Prah pristátia</translation>
    </message>
    <message>
        <source>Landing detector force threshold</source>
        <translation>Silový prah detektora pristátia</translation>
    </message>
    <message>
        <source>Collision threshold</source>
        <translation>Prah kolízie</translation>
    </message>
    <message>
        <source>Collision detector force threshold (eq. 28–31)</source>
        <translation>Silový prah detektora kolízie (rov. 28–31)</translation>
    </message>
    <message>
        <source>Vehicle</source>
        <translation>Dron</translation>
    </message>
    <message>
        <source>Nominal mass</source>
        <translation>Nominálna hmotnosť</translation>
    </message>
    <message>
        <source>Nominal mass m</source>
        <translation>Nominálna hmotnosť m</translation>
    </message>
    <message>
        <source>Apply</source>
        <translation>Použiť</translation>
    </message>
    <message>
        <source>Revert</source>
        <translation>Vrátiť</translation>
    </message>
    <message>
        <source>This vehicle</source>
        <translation>Tento dron</translation>
    </message>
    <message>
        <source>Selection</source>
        <translation>Výber</translation>
    </message>
    <message>
        <source>All vehicles</source>
        <translation>Všetky drony</translation>
    </message>
    <message>
        <source>Save profile…</source>
        <translation>Uložiť profil…</translation>
    </message>
    <message>
        <source>Load profile…</source>
        <translation>Načítať profil…</translation>
    </message>
    <message>
        <source>Write the edited gains</source>
        <translation>Zapísať upravené zosilnenia</translation>
    </message>
    <message>
        <source>Back to the values from before the edits</source>
        <translation>Späť na hodnoty spred úprav</translation>
    </message>
    <message>
        <source>Apply to</source>
        <translation>Použiť na</translation>
    </message>
    <message>
        <source>No vehicle selected</source>
        <translation>Nie je vybraný žiadny dron</translation>
    </message>
    <message>
        <source>Gains of %1</source>
        <translation>Zosilnenia %1</translation>
    </message>
    <message>
        <source>Nothing to apply: no gain differs from the vehicle&apos;s.</source>
        <translation>Nie je čo použiť: žiadne zosilnenie sa nelíši od dronu.</translation>
    </message>
    <message numerus="yes">
        <source>Writing %n gain(s)…</source>
        <translation>
            <numerusform>Zapisuje sa %n zosilnenie…</numerusform>
            <numerusform>Zapisujú sa %n zosilnenia…</numerusform>
            <numerusform>Zapisuje sa %n zosilnení…</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Writing back %n gain(s) from before the edits…</source>
        <translation>
            <numerusform>Zapisuje sa späť %n zosilnenie spred úprav…</numerusform>
            <numerusform>Zapisujú sa späť %n zosilnenia spred úprav…</numerusform>
            <numerusform>Zapisuje sa späť %n zosilnení spred úprav…</numerusform>
        </translation>
    </message>
    <message>
        <source>Edits discarded.</source>
        <translation>Úpravy zahodené.</translation>
    </message>
</context>
<context>
    <name>ns::ui</name>
    <message>
        <source>Draw a figure of the flight log LOGFILE without a window and exit.</source>
        <translation>Nakresliť graf letového záznamu LOGFILE bez okna a skončiť.</translation>
    </message>
    <message>
        <source>Figure preset: %1.</source>
        <translation>Predvoľba grafu: %1.</translation>
    </message>
    <message>
        <source>PNG file the figure goes to.</source>
        <translation>Súbor PNG, do ktorého sa graf uloží.</translation>
    </message>
    <message>
        <source>Figure size in pixels (default 1200x800).</source>
        <translation>Veľkosť grafu v pixeloch (predvolene 1200x800).</translation>
    </message>
    <message>
        <source>Vehicle ids for the figure, comma separated (default: the first).</source>
        <translation>Id dronov pre graf oddelené čiarkou (predvolene prvý).</translation>
    </message>
    <message>
        <source>A flight log (.nslog) to open in the log viewer.</source>
        <translation>Letový záznam (.nslog), ktorý sa otvorí v prehliadači záznamov.</translation>
    </message>
    <message>
        <source>Unknown preset &apos;%1&apos; (%2).</source>
        <translation>Neznáma predvoľba „%1“ (%2).</translation>
    </message>
    <message>
        <source>&apos;%1&apos; has no vehicles to plot.</source>
        <translation>„%1“ neobsahuje žiadne drony na vykreslenie.</translation>
    </message>
    <message>
        <source>&apos;%1&apos; has none of the channels of the %2 preset (%3).</source>
        <translation>„%1“ nemá žiadny z kanálov predvoľby %2 (%3).</translation>
    </message>
    <message>
        <source>--render needs --out FIG.png</source>
        <translation>--render potrebuje --out FIG.png</translation>
    </message>
    <message>
        <source>--size wants WxH, e.g. 1200x800, got &apos;%1&apos;</source>
        <translation>--size očakáva ŠxV, napr. 1200x800, dostalo „%1“</translation>
    </message>
    <message>
        <source>--vehicles wants ids like 0,1, got &apos;%1&apos;</source>
        <translation>--vehicles očakáva id ako 0,1, dostalo „%1“</translation>
    </message>
    <message>
        <source>cannot write %1</source>
        <translation>%1 sa nedá zapísať</translation>
    </message>
    <message>
        <source>figure %1 written</source>
        <translation>graf %1 zapísaný</translation>
    </message>
    <message>
        <source>Vehicle name for the figure, e.g. cf1 (repeat it or separate names by commas).</source>
        <translation>Názov vozidla pre obrázok, napr. cf1 (zopakujte ho alebo oddeľte názvy čiarkami).</translation>
    </message>
    <message>
        <source>Start of the figure&apos;s time window in seconds of the log&apos;s time axis (default: the start of the recording).</source>
        <translation>Začiatok časového okna obrázka v sekundách časovej osi záznamu (predvolene: začiatok záznamu).</translation>
    </message>
    <message>
        <source>End of the figure&apos;s time window in seconds (default: the end of the recording).</source>
        <translation>Koniec časového okna obrázka v sekundách (predvolene: koniec záznamu).</translation>
    </message>
    <message>
        <source>--%1 wants a time in seconds, e.g. 12.5, got &apos;%2&apos;</source>
        <translation>--%1 očakáva čas v sekundách, napr. 12.5, dostal &apos;%2&apos;</translation>
    </message>
    <message>
        <source>&apos;%1&apos; has no vehicle named &apos;%2&apos; (it has: %3).</source>
        <translation>&apos;%1&apos; nemá vozidlo s názvom &apos;%2&apos; (má: %3).</translation>
    </message>
    <message>
        <source>The time window must end after it starts (--from %1 s, --to %2 s).</source>
        <translation>Časové okno musí skončiť až po svojom začiatku (--from %1 s, --to %2 s).</translation>
    </message>
    <message>
        <source>The time window %1 s … %2 s is not inside the recording (%3 s … %4 s).</source>
        <translation>Časové okno %1 s … %2 s nie je vnútri záznamu (%3 s … %4 s).</translation>
    </message>
    <message>
        <source>The time window must be at least 1 ms long.</source>
        <translation>Časové okno musí byť dlhé aspoň 1 ms.</translation>
    </message>
    <message>
        <source>&apos;%1&apos; has no samples of the %2 preset between %3 s and %4 s: no figure.</source>
        <translation>„%1“ nemá medzi %3 s a %4 s žiadne vzorky predvoľby %2: obrázok nevznikol.</translation>
    </message>
</context>
<context>
    <name>ns::ui::Calibration</name>
    <message>
        <source>Marker calibration (q_bm)…</source>
        <translation>Kalibrácia značiek (q_bm)…</translation>
    </message>
    <message>
        <source>Marker calibration</source>
        <translation>Kalibrácia značiek</translation>
    </message>
    <message>
        <source>Align mocap frame to gravity…</source>
        <translation>Zarovnať sústavu mocap s gravitáciou…</translation>
    </message>
    <message>
        <source>Mocap frame alignment</source>
        <translation>Zarovnanie sústavy mocap</translation>
    </message>
</context>
<context>
    <name>ns::ui::CalibrationController</name>
    <message>
        <source>cancelled by the operator</source>
        <translation>zrušené operátorom</translation>
    </message>
    <message>
        <source>The roster in memory is updated (no roster file to save to).</source>
        <translation>Zoznam roja v pamäti je aktualizovaný (niet súboru, do ktorého by sa uložil).</translation>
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
        <translation>Gamepady nie sú dostupné (SDL: %1). Zvyšok stanice funguje.</translation>
    </message>
    <message>
        <source>%1: %2 — using the default mapping</source>
        <translation>%1: %2 — použije sa predvolené priradenie</translation>
    </message>
    <message>
        <source>Plugged-in gamepads; the chosen one flies</source>
        <translation>Pripojené gamepady; riadi vybraný</translation>
    </message>
    <message>
        <source>Gamepad</source>
        <translation>Gamepad</translation>
    </message>
    <message>
        <source>Fly this vehicle</source>
        <translation>Riadiť tento dron</translation>
    </message>
    <message>
        <source>Make the chosen vehicle the gamepad&apos;s target (stop manual mode on the current one first)</source>
        <translation>Nastaviť vybraný dron ako cieľ gamepadu (najprv vypnite ručné riadenie aktuálneho)</translation>
    </message>
    <message>
        <source>Vehicle</source>
        <translation>Dron</translation>
    </message>
    <message>
        <source>Start manual</source>
        <translation>Zapnúť ručné riadenie</translation>
    </message>
    <message>
        <source>Stop manual</source>
        <translation>Vypnúť ručné riadenie</translation>
    </message>
    <message>
        <source>Take off</source>
        <translation>Vzlietnuť</translation>
    </message>
    <message>
        <source>Land</source>
        <translation>Pristáť</translation>
    </message>
    <message>
        <source>Sticks</source>
        <translation>Páčky</translation>
    </message>
    <message>
        <source> m/s</source>
        <translation> m/s</translation>
    </message>
    <message>
        <source>Max speed</source>
        <translation>Max. rýchlosť</translation>
    </message>
    <message>
        <source>Deadband (all sticks)</source>
        <translation>Mŕtve pásmo (všetky páčky)</translation>
    </message>
    <message>
        <source>Expo (all sticks)</source>
        <translation>Expo (všetky páčky)</translation>
    </message>
    <message>
        <source>Axes</source>
        <translation>Osi</translation>
    </message>
    <message>
        <source>Mapping</source>
        <translation>Priradenie</translation>
    </message>
    <message>
        <source>Stop manual mode before taking off.</source>
        <translation>Pred vzletom vypnite ručné riadenie.</translation>
    </message>
    <message>
        <source>Choose a vehicle first.</source>
        <translation>Najprv vyberte dron.</translation>
    </message>
    <message>
        <source>That gamepad cannot fly: it has no mapping.</source>
        <translation>Tento gamepad nemôže riadiť: nemá priradenie.</translation>
    </message>
    <message>
        <source>Binding cancelled.</source>
        <translation>Priraďovanie zrušené.</translation>
    </message>
    <message>
        <source>Loaded %1</source>
        <translation>Načítané %1</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>Uložené %1</translation>
    </message>
    <message>
        <source>Not saved: %1</source>
        <translation>Neuložené: %1</translation>
    </message>
    <message>
        <source>E-stop: %1</source>
        <translation>E-STOP: %1</translation>
    </message>
    <message>
        <source>Take-off of %1 refused: %2</source>
        <translation>Vzlet %1 odmietnutý: %2</translation>
    </message>
    <message>
        <source>Landing of %1 refused: %2</source>
        <translation>Pristátie %1 odmietnuté: %2</translation>
    </message>
    <message>
        <source>The gamepad flies no vehicle.</source>
        <translation>Gamepad neriadi žiadny dron.</translation>
    </message>
    <message>
        <source>The gamepad flies %1.</source>
        <translation>Gamepad riadi %1.</translation>
    </message>
    <message>
        <source>Manual: the sticks fly %1.</source>
        <translation>Ručne: páčky riadia %1.</translation>
    </message>
    <message>
        <source>Manual: centre all sticks — %1 holds until then.</source>
        <translation>Ručne: vycentrujte všetky páčky — %1 dovtedy drží polohu.</translation>
    </message>
    <message>
        <source>Sticks centred: the sticks fly %1.</source>
        <translation>Páčky vycentrované: páčky riadia %1.</translation>
    </message>
    <message>
        <source>Manual mode off for %1.</source>
        <translation>Ručné riadenie %1 vypnuté.</translation>
    </message>
    <message>
        <source>Manual mode refused: choose a vehicle first.</source>
        <translation>Ručné riadenie odmietnuté: najprv vyberte dron.</translation>
    </message>
    <message>
        <source>Manual mode refused: no gamepad — plug one in (or check its mapping).</source>
        <translation>Ručné riadenie odmietnuté: žiadny gamepad — pripojte ho (alebo skontrolujte jeho priradenie).</translation>
    </message>
    <message>
        <source>Manual mode refused: %1 is not flying — take off first.</source>
        <translation>Ručné riadenie odmietnuté: %1 neletí — najprv vzlietnite.</translation>
    </message>
    <message>
        <source>Gamepad lost — %1 holds its setpoint; reconnect and start manual again, or land it.</source>
        <translation>Gamepad stratený — %1 drží žiadanú polohu; pripojte ho a znova zapnite ručné riadenie, alebo pristaňte.</translation>
    </message>
    <message>
        <source>Gamepad ready.</source>
        <translation>Gamepad pripravený.</translation>
    </message>
    <message>
        <source>E-STOP sent to every vehicle — motors off, reboot to fly.</source>
        <translation>E-STOP odoslaný všetkým dronom — motory vypnuté, na let reštartujte.</translation>
    </message>
    <message>
        <source>Taking off %1.</source>
        <translation>%1 vzlieta.</translation>
    </message>
    <message>
        <source>Landing %1.</source>
        <translation>%1 pristáva.</translation>
    </message>
    <message>
        <source>Target not switched: stop manual mode on %1 first.</source>
        <translation>Cieľ nezmenený: najprv vypnite ručné riadenie %1.</translation>
    </message>
    <message>
        <source>The station refused manual mode for %1: %2</source>
        <translation>Stanica odmietla ručné riadenie %1: %2</translation>
    </message>
    <message>
        <source>Manual mode on %1 ended by the station (%2).</source>
        <translation>Stanica ukončila ručné riadenie %1 (%2).</translation>
    </message>
    <message>
        <source>Binding cancelled: manual mode is on.</source>
        <translation>Priraďovanie zrušené: ručné riadenie je zapnuté.</translation>
    </message>
    <message>
        <source>Stop manual mode on %1 before switching to %2.</source>
        <translation>Pred prepnutím na %2 vypnite ručné riadenie %1.</translation>
    </message>
    <message>
        <source>Stop manual mode before changing a binding.</source>
        <translation>Pred zmenou priradenia vypnite ručné riadenie.</translation>
    </message>
    <message>
        <source>Plug in a gamepad first.</source>
        <translation>Najprv pripojte gamepad.</translation>
    </message>
    <message>
        <source>%1 has no mapping (GUID %2): add a line for it to %3.</source>
        <translation>%1 nemá priradenie (GUID %2): pridajte preň riadok do %3.</translation>
    </message>
    <message>
        <source>no gamepad — plug one in</source>
        <translation>žiadny gamepad — pripojte ho</translation>
    </message>
    <message>
        <source>gamepads unavailable</source>
        <translation>gamepady nedostupné</translation>
    </message>
    <message>
        <source>no gamepad</source>
        <translation>žiadny gamepad</translation>
    </message>
    <message>
        <source>manual off</source>
        <translation>ručné riadenie vypnuté</translation>
    </message>
    <message>
        <source>A stick is not centred: manual mode will hold the vehicle until every stick is centred.</source>
        <translation>Páčka nie je v strede: ručné riadenie bude držať dron, kým nebudú všetky páčky v strede.</translation>
    </message>
    <message>
        <source>centre the sticks</source>
        <translation>vycentrujte páčky</translation>
    </message>
    <message>
        <source>A stick was not centred when manual mode started: %1 holds its position until every stick is centred.</source>
        <translation>Pri zapnutí ručného riadenia nebola páčka v strede: %1 drží polohu, kým nebudú všetky páčky v strede.</translation>
    </message>
    <message>
        <source>MANUAL — sticks fly</source>
        <translation>RUČNE — riadia páčky</translation>
    </message>
    <message>
        <source>MANUAL — waiting for the station</source>
        <translation>RUČNE — čaká sa na stanicu</translation>
    </message>
    <message>
        <source>holding — gamepad lost</source>
        <translation>drží polohu — gamepad stratený</translation>
    </message>
    <message>
        <source>Gamepad lost: %1 holds its setpoint. Reconnect and start manual again, or land it.</source>
        <translation>Gamepad stratený: %1 drží žiadanú polohu. Pripojte ho a znova zapnite ručné riadenie, alebo pristaňte.</translation>
    </message>
</context>
<context>
    <name>ns::ui::LanguageMenu</name>
    <message>
        <source>The console will be in %1 from its next start.</source>
        <translation>Konzola bude od ďalšieho spustenia v jazyku %1.</translation>
    </message>
    <message>
        <source>This start&apos;s language was set by %1, which takes precedence over this menu while it is given.</source>
        <translation>Jazyk tohto spustenia určilo %1, ktoré má prednosť pred touto ponukou, kým je zadané.</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>Jazyk</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Jazyk</translation>
    </message>
    <message>
        <source>Now %1; %2 from the next start</source>
        <translation>Teraz %1; od ďalšieho spustenia %2</translation>
    </message>
</context>
<context>
    <name>ns::ui::LogViewerWindow</name>
    <message>
        <source>Log viewer</source>
        <translation>Prehliadač záznamov</translation>
    </message>
    <message>
        <source>Open a flight log (.nslog) with File → Open log…, or drop one here.</source>
        <translation>Otvorte letový záznam (.nslog) cez Súbor → Otvoriť záznam…, alebo ho sem pretiahnite.</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Súbor</translation>
    </message>
    <message>
        <source>&amp;Open log…</source>
        <translation>&amp;Otvoriť záznam…</translation>
    </message>
    <message>
        <source>Export visible range to &amp;CSV…</source>
        <translation>Exportovať viditeľný rozsah do &amp;CSV…</translation>
    </message>
    <message>
        <source>Export panel to &amp;PNG…</source>
        <translation>Exportovať panel do &amp;PNG…</translation>
    </message>
    <message>
        <source>Check file for &amp;damage</source>
        <translation>Skontrolovať &amp;poškodenie súboru</translation>
    </message>
    <message>
        <source>No damaged chunks.</source>
        <translation>Žiadne poškodené bloky.</translation>
    </message>
    <message numerus="yes">
        <source>%n damaged chunk(s) skipped.</source>
        <translation>
            <numerusform>%n poškodený blok preskočený.</numerusform>
            <numerusform>%n poškodené bloky preskočené.</numerusform>
            <numerusform>%n poškodených blokov preskočených.</numerusform>
        </translation>
    </message>
    <message>
        <source>&amp;Close</source>
        <translation>&amp;Zavrieť</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Zobraziť</translation>
    </message>
    <message>
        <source>&amp;Add plot panel</source>
        <translation>&amp;Pridať panel grafu</translation>
    </message>
    <message>
        <source>&amp;Remove current panel</source>
        <translation>O&amp;dstrániť aktuálny panel</translation>
    </message>
    <message>
        <source>Show &amp;whole recording</source>
        <translation>Zobraziť &amp;celý záznam</translation>
    </message>
    <message>
        <source>&amp;Presets</source>
        <translation>Pre&amp;dvoľby</translation>
    </message>
    <message>
        <source>All vehicles</source>
        <translation>Všetky drony</translation>
    </message>
    <message>
        <source>Cannot open the log</source>
        <translation>Záznam sa nedá otvoriť</translation>
    </message>
    <message>
        <source>Log viewer — %1</source>
        <translation>Prehliadač záznamov — %1</translation>
    </message>
    <message>
        <source>%1 vehicles, %2 channels, %3 s</source>
        <translation>dronov: %1, kanálov: %2, %3 s</translation>
    </message>
    <message>
        <source>not closed cleanly (the recorder stopped early): showing what was saved</source>
        <translation>neuzavretý správne (záznamník skončil predčasne): zobrazuje sa, čo sa uložilo</translation>
    </message>
    <message numerus="yes">
        <source>%n damaged chunk(s) skipped</source>
        <translation>
            <numerusform>%n poškodený blok preskočený</numerusform>
            <numerusform>%n poškodené bloky preskočené</numerusform>
            <numerusform>%n poškodených blokov preskočených</numerusform>
        </translation>
    </message>
    <message>
        <source>damaged file, showing what could be read: %1</source>
        <translation>poškodený súbor, zobrazené je, čo sa dalo prečítať: %1</translation>
    </message>
    <message>
        <source>Open flight log</source>
        <translation>Otvoriť letový záznam</translation>
    </message>
    <message>
        <source>Flight logs (*.nslog);;All files (*)</source>
        <translation>Letové záznamy (*.nslog);;Všetky súbory (*)</translation>
    </message>
    <message>
        <source>No plot panel to export.</source>
        <translation>Niet panelu grafu na export.</translation>
    </message>
    <message>
        <source>Cannot write %1.</source>
        <translation>Nedá sa zapísať %1.</translation>
    </message>
    <message>
        <source>Export visible range</source>
        <translation>Exportovať viditeľný rozsah</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>Súbory CSV (*.csv)</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>Export zlyhal</translation>
    </message>
    <message>
        <source>Export panel</source>
        <translation>Exportovať panel</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>Obrázky PNG (*.png)</translation>
    </message>
    <message>
        <source>Open &amp;log…</source>
        <translation>Otvoriť &amp;záznam…</translation>
    </message>
    <message>
        <source>No log to export.</source>
        <translation>Niet záznamu na export.</translation>
    </message>
</context>
<context>
    <name>ns::ui::MainWindow</name>
    <message>
        <source>Land all</source>
        <translation>Pristáť všetky</translation>
    </message>
    <message>
        <source>Go-to</source>
        <translation>Presun</translation>
    </message>
    <message>
        <source>Actions</source>
        <translation>Akcie</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>Pripojiť</translation>
    </message>
    <message>
        <source>Take off</source>
        <translation>Vzlietnuť</translation>
    </message>
    <message>
        <source>Land</source>
        <translation>Pristáť</translation>
    </message>
    <message>
        <source>Go to…</source>
        <translation>Letieť na…</translation>
    </message>
    <message>
        <source>Grid</source>
        <translation>Mriežka</translation>
    </message>
    <message>
        <source>Circle</source>
        <translation>Kruh</translation>
    </message>
    <message>
        <source>◀ Prev</source>
        <translation>◀ Predch.</translation>
    </message>
    <message>
        <source>Next ▶</source>
        <translation>Ďalší ▶</translation>
    </message>
    <message>
        <source>All</source>
        <translation>Všetky</translation>
    </message>
    <message>
        <source>E-STOP  (Space / Esc)</source>
        <translation>E-STOP  (medzerník / Esc)</translation>
    </message>
    <message>
        <source>&amp;Swarm</source>
        <translation>&amp;Roj</translation>
    </message>
    <message>
        <source>E-STOP all</source>
        <translation>E-STOP všetkých</translation>
    </message>
    <message>
        <source>Quit</source>
        <translation>Ukončiť</translation>
    </message>
    <message>
        <source>&amp;Plots</source>
        <translation>&amp;Grafy</translation>
    </message>
    <message>
        <source>mocap %1 Hz (expected ≥ 50)</source>
        <translation>mocap %1 Hz (očakávané ≥ 50)</translation>
    </message>
    <message>
        <source>%1 latency %2 ms</source>
        <translation>%1: oneskorenie %2 ms</translation>
    </message>
    <message>
        <source>%1 ack rate %2 %</source>
        <translation>%1: potvrdených %2 %</translation>
    </message>
    <message>
        <source>%1 mocap %2 ms old</source>
        <translation>%1: mocap starý %2 ms</translation>
    </message>
    <message>
        <source>⚠ Link health: </source>
        <translation>⚠ Stav spojenia: </translation>
    </message>
    <message>
        <source>mocap %1 Hz · worst link %2 %</source>
        <translation>mocap %1 Hz · najhoršie spojenie %2 %</translation>
    </message>
    <message>
        <source>Target: all vehicles</source>
        <translation>Cieľ: všetky drony</translation>
    </message>
    <message>
        <source>Target: %1</source>
        <translation>Cieľ: %1</translation>
    </message>
    <message>
        <source>nanoswarm — %1</source>
        <translation>nanoswarm — %1</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Súbor</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Zobraziť</translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation>&amp;Nástroje</translation>
    </message>
    <message>
        <source>E-STOP all (Space / Esc)</source>
        <translation>E-STOP všetkých (medzerník / Esc)</translation>
    </message>
    <message>
        <source>: done</source>
        <translation>: hotovo</translation>
    </message>
    <message>
        <source>select one vehicle (N / P) for a go-to</source>
        <translation>na presun vyberte jeden dron (N / P)</translation>
    </message>
    <message>
        <source>Go to — %1</source>
        <translation>Presun — %1</translation>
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
        <translation>Reštartovať</translation>
    </message>
    <message>
        <source>Reboot the selection, or every vehicle (R)</source>
        <translation>Reštartovať výber alebo všetky drony (R)</translation>
    </message>
    <message>
        <source>Reboot all</source>
        <translation>Reštartovať všetky</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Vehicle console</source>
        <translation>Konzola dronu</translation>
    </message>
    <message>
        <source>The console lines of the selected vehicle (or double-click it in the swarm table)</source>
        <translation>Riadky konzoly vybraného dronu (alebo naň dvakrát kliknite v tabuľke roja)</translation>
    </message>
</context>
<context>
    <name>ns::ui::QuitGuard</name>
    <message>
        <source>1 vehicle is airborne.</source>
        <translation>1 dron je vo vzduchu.</translation>
    </message>
    <message numerus="yes">
        <source>%n vehicles are airborne.</source>
        <translation>
            <numerusform>%n dron je vo vzduchu.</numerusform>
            <numerusform>%n drony sú vo vzduchu.</numerusform>
            <numerusform>%n dronov je vo vzduchu.</numerusform>
        </translation>
    </message>
    <message>
        <source>Quit nanoswarm</source>
        <translation>Ukončiť nanoswarm</translation>
    </message>
    <message>
        <source>Land all and quit when they are down, E-STOP them and quit, or keep flying.</source>
        <translation>Nechajte všetky pristáť a ukončite, keď budú dole, zastavte ich cez E-STOP a ukončite, alebo lietajte ďalej.</translation>
    </message>
    <message>
        <source>Land all</source>
        <translation>Pristáť všetky</translation>
    </message>
    <message>
        <source>E-STOP</source>
        <translation>E-STOP</translation>
    </message>
    <message>
        <source>Landing every vehicle; nanoswarm quits when they are down.</source>
        <translation>Všetky drony pristávajú; nanoswarm sa ukončí, keď budú dole.</translation>
    </message>
</context>
<context>
    <name>ns::ui::RecorderControls</name>
    <message>
        <source>Recorder</source>
        <translation>Záznamník</translation>
    </message>
    <message>
        <source>Start or stop recording everything to a flight log</source>
        <translation>Spustiť alebo zastaviť záznam všetkého do letového záznamu</translation>
    </message>
    <message>
        <source>Auto-record</source>
        <translation>Automatický záznam</translation>
    </message>
    <message>
        <source>Record while any vehicle is flying</source>
        <translation>Zaznamenávať, kým letí akýkoľvek dron</translation>
    </message>
    <message>
        <source>Export CSV…</source>
        <translation>Exportovať CSV…</translation>
    </message>
    <message>
        <source>Cannot start a recording: %1</source>
        <translation>Záznam sa nedá spustiť: %1</translation>
    </message>
    <message>
        <source>■ Stop recording</source>
        <translation>■ Zastaviť záznam</translation>
    </message>
    <message>
        <source>● Record</source>
        <translation>● Zaznamenávať</translation>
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
        <translation>nezaznamenáva sa</translation>
    </message>
    <message>
        <source>last: %1</source>
        <translation>posledný: %1</translation>
    </message>
    <message>
        <source>(error: %1)</source>
        <translation>(chyba: %1)</translation>
    </message>
    <message>
        <source>Export CSV</source>
        <translation>Export CSV</translation>
    </message>
    <message>
        <source>An export is still running.</source>
        <translation>Export ešte prebieha.</translation>
    </message>
    <message>
        <source>Export a flight log as CSV</source>
        <translation>Exportovať letový záznam ako CSV</translation>
    </message>
    <message>
        <source>Flight logs (*.nslog)</source>
        <translation>Letové záznamy (*.nslog)</translation>
    </message>
    <message>
        <source>One file per vehicle (time + one column per channel)</source>
        <translation>Jeden súbor na dron (čas + jeden stĺpec na kanál)</translation>
    </message>
    <message>
        <source>Long format (t_s, vehicle, channel, value)</source>
        <translation>Dlhý formát (t_s, vehicle, channel, value)</translation>
    </message>
    <message>
        <source>Layout:</source>
        <translation>Rozloženie:</translation>
    </message>
    <message>
        <source>Export CSV into</source>
        <translation>Exportovať CSV do</translation>
    </message>
    <message numerus="yes">
        <source>%n file(s) written:</source>
        <translation>
            <numerusform>%n súbor zapísaný:</numerusform>
            <numerusform>%n súbory zapísané:</numerusform>
            <numerusform>%n súborov zapísaných:</numerusform>
        </translation>
    </message>
    <message>
        <source>Export failed: %1</source>
        <translation>Export zlyhal: %1</translation>
    </message>
</context>
<context>
    <name>ns::ui::RosterEditor</name>
    <message>
        <source>Line %1, field %2.</source>
        <translation>Riadok %1, pole %2.</translation>
    </message>
    <message>
        <source>Line %1.</source>
        <translation>Riadok %1.</translation>
    </message>
    <message>
        <source>Field %1.</source>
        <translation>Pole %1.</translation>
    </message>
    <message>
        <source>The running station keeps the roster it was started with. An edited roster takes effect on the next start: save it and run nanoswarm --roster FILE.</source>
        <translation>Bežiaca stanica si ponechá zoznam roja, s ktorým bola spustená. Upravený zoznam platí od ďalšieho spustenia: uložte ho a spustite nanoswarm --roster SÚBOR.</translation>
    </message>
    <message>
        <source>Add vehicle</source>
        <translation>Pridať dron</translation>
    </message>
    <message>
        <source>Duplicate</source>
        <translation>Duplikovať</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Odstrániť</translation>
    </message>
    <message>
        <source>Check</source>
        <translation>Skontrolovať</translation>
    </message>
    <message>
        <source>Open…</source>
        <translation>Otvoriť…</translation>
    </message>
    <message>
        <source>Save as…</source>
        <translation>Uložiť ako…</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Zavrieť</translation>
    </message>
    <message>
        <source>The roster is valid.</source>
        <translation>Zoznam roja je platný.</translation>
    </message>
    <message>
        <source>%1: not changed — %2</source>
        <translation>%1: nezmenené — %2</translation>
    </message>
    <message>
        <source>Not loaded: %1</source>
        <translation>Nenačítané: %1</translation>
    </message>
    <message>
        <source>Not loaded: %1: %2</source>
        <translation>Nenačítané: %1: %2</translation>
    </message>
    <message>
        <source>Not saved: %1</source>
        <translation>Neuložené: %1</translation>
    </message>
    <message>
        <source>Open roster</source>
        <translation>Otvoriť zoznam roja</translation>
    </message>
    <message>
        <source>Roster (*.yaml *.yml)</source>
        <translation>Zoznam roja (*.yaml *.yml)</translation>
    </message>
    <message>
        <source>Save roster as</source>
        <translation>Uložiť zoznam roja ako</translation>
    </message>
    <message>
        <source>untitled roster</source>
        <translation>nepomenovaný zoznam roja</translation>
    </message>
    <message>
        <source>Roster — %1%2</source>
        <translation>Zoznam roja — %1%2</translation>
    </message>
    <message>
        <source>Open roster…</source>
        <translation>Otvoriť zoznam roja…</translation>
    </message>
    <message>
        <source>Edit roster…</source>
        <translation>Upraviť zoznam roja…</translation>
    </message>
    <message>
        <source>Save roster as…</source>
        <translation>Uložiť zoznam roja ako…</translation>
    </message>
</context>
<context>
    <name>ns::ui::RosterTableModel</name>
    <message>
        <source>On</source>
        <translation>Zap.</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Názov</translation>
    </message>
    <message>
        <source>URI</source>
        <translation>URI</translation>
    </message>
    <message>
        <source>Rigid body</source>
        <translation>Tuhé teleso</translation>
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
        <translation>Kalibrácia značiek: klonenie, klopenie, zatáčanie (°)</translation>
    </message>
    <message>
        <source>Mass (g)</source>
        <translation>Hmotnosť (g)</translation>
    </message>
    <message>
        <source>Type</source>
        <translation>Typ</translation>
    </message>
    <message>
        <source>q_bm from the roster; the station applies it to the poses</source>
        <translation>q_bm zo zoznamu roja; stanica ho aplikuje na polohy</translation>
    </message>
    <message>
        <source>None: the vehicle&apos;s own calibration is used. Type roll, pitch, yaw in degrees to set one.</source>
        <translation>Žiadna: použije sa vlastná kalibrácia dronu. Na nastavenie zadajte klonenie, klopenie, zatáčanie v stupňoch.</translation>
    </message>
    <message>
        <source>Written to the vehicle&apos;s veh.mass at connect</source>
        <translation>Pri pripojení sa zapíše do veh.mass dronu</translation>
    </message>
    <message>
        <source>Empty: the vehicle keeps its own mass parameter</source>
        <translation>Prázdne: dron si ponechá vlastný parameter hmotnosti</translation>
    </message>
    <message>
        <source>radio://&lt;dongle&gt;/&lt;channel&gt;/&lt;rate&gt;/&lt;address&gt; or udp://host:port</source>
        <translation>radio://&lt;dongle&gt;/&lt;kanál&gt;/&lt;rýchlosť&gt;/&lt;adresa&gt; alebo udp://host:port</translation>
    </message>
    <message>
        <source>none</source>
        <translation>žiadna</translation>
    </message>
    <message>
        <source>(vehicle&apos;s)</source>
        <translation>(z dronu)</translation>
    </message>
    <message>
        <source>a vehicle needs a name</source>
        <translation>dron potrebuje názov</translation>
    </message>
    <message>
        <source>a rigid-body id is a whole number from 0 to 2147483647</source>
        <translation>id tuhého telesa je celé číslo od 0 do 2147483647</translation>
    </message>
    <message>
        <source>a position in metres, e.g. 0.5</source>
        <translation>poloha v metroch, napr. 0.5</translation>
    </message>
    <message>
        <source>three angles in degrees: roll, pitch, yaw</source>
        <translation>tri uhly v stupňoch: klonenie, klopenie, zatáčanie</translation>
    </message>
    <message>
        <source>roll and pitch must be within ±28.6° (0.5 rad)</source>
        <translation>klonenie a klopenie musia byť v rozsahu ±28.6° (0.5 rad)</translation>
    </message>
    <message>
        <source>mass in grams, between 5 and 500</source>
        <translation>hmotnosť v gramoch, od 5 do 500</translation>
    </message>
</context>
<context>
    <name>ns::ui::Translator</name>
    <message>
        <source>Language of the console: en, sk or de (default: the one chosen in View → Language, else the system&apos;s).</source>
        <translation>Jazyk konzoly: en, sk alebo de (predvolene ten zvolený v Zobraziť → Jazyk, inak jazyk systému).</translation>
    </message>
</context>
<context>
    <name>ns::ui::TuningController</name>
    <message>
        <source>Gains</source>
        <translation>Zosilnenia</translation>
    </message>
    <message>
        <source>Step test</source>
        <translation>Skokový test</translation>
    </message>
    <message>
        <source>%1: no parameter table yet (connect it first)</source>
        <translation>%1: zatiaľ bez tabuľky parametrov (najprv ho pripojte)</translation>
    </message>
    <message>
        <source>%1: %2 parameters, %3 values known</source>
        <translation>%1: parametrov: %2, známych hodnôt: %3</translation>
    </message>
    <message>
        <source>%1: reading parameters %2/%3</source>
        <translation>%1: načítavajú sa parametre %2/%3</translation>
    </message>
    <message>
        <source>%1: %2 parameter(s) could not be read</source>
        <translation>%1: nepodarilo sa načítať parametre: %2</translation>
    </message>
    <message>
        <source>%1: %2 = %3 (confirmed)</source>
        <translation>%1: %2 = %3 (potvrdené)</translation>
    </message>
    <message>
        <source>%1: %2: write failed (%3)</source>
        <translation>%1: %2: zápis zlyhal (%3)</translation>
    </message>
    <message>
        <source>No vehicle to apply the gains to.</source>
        <translation>Niet dronu, na ktorý by sa zosilnenia použili.</translation>
    </message>
    <message>
        <source>Applied: %1 write(s) confirmed.</source>
        <translation>Použité: potvrdené zápisy: %1.</translation>
    </message>
    <message>
        <source>%1 of %2 write(s) failed: %3</source>
        <translation>Zlyhalo zápisov: %1 z %2: %3</translation>
    </message>
    <message>
        <source>%1: %2: %3</source>
        <translation>%1: %2: %3</translation>
    </message>
    <message>
        <source>Save gain profile</source>
        <translation>Uložiť profil zosilnení</translation>
    </message>
    <message>
        <source>Gain profiles (*.yaml *.yml)</source>
        <translation>Profily zosilnení (*.yaml *.yml)</translation>
    </message>
    <message>
        <source>Saved %1 gain(s) to %2</source>
        <translation>Zosilnenia (%1) uložené do %2</translation>
    </message>
    <message>
        <source>Load gain profile</source>
        <translation>Načítať profil zosilnení</translation>
    </message>
    <message>
        <source>Loaded %1 of %2 value(s) into the editors; Apply writes them.</source>
        <translation>Do editorov načítané hodnoty: %1 z %2; Použiť ich zapíše.</translation>
    </message>
    <message>
        <source>Some entries were left out:
%1</source>
        <translation>Niektoré položky boli vynechané:
%1</translation>
    </message>
</context>
<context>
    <name>ns::station::AxisMonitorModel</name>
    <message>
        <source>no gamepad</source>
        <translation>žiadny gamepad</translation>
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
        <translation>os zariadenia</translation>
    </message>
    <message>
        <source>Axis</source>
        <translation>Os</translation>
    </message>
    <message>
        <source>Input</source>
        <translation>Vstup</translation>
    </message>
    <message>
        <source>Raw</source>
        <translation>Surová</translation>
    </message>
    <message>
        <source>Shaped</source>
        <translation>Upravená</translation>
    </message>
    <message>
        <source>Command</source>
        <translation>Príkaz</translation>
    </message>
</context>
<context>
    <name>ns::station::GamepadAction</name>
    <message>
        <source>Forward / back (x)</source>
        <translation>Dopredu / dozadu (x)</translation>
    </message>
    <message>
        <source>Left / right (y)</source>
        <translation>Doľava / doprava (y)</translation>
    </message>
    <message>
        <source>Up / down (z)</source>
        <translation>Hore / dole (z)</translation>
    </message>
    <message>
        <source>Yaw (counter-clockwise)</source>
        <translation>Zatáčanie (proti smeru hodinových ručičiek)</translation>
    </message>
    <message>
        <source>Take off</source>
        <translation>Vzlietnuť</translation>
    </message>
    <message>
        <source>Land</source>
        <translation>Pristáť</translation>
    </message>
    <message>
        <source>E-stop</source>
        <translation>E-STOP</translation>
    </message>
    <message>
        <source>Manual mode on / off</source>
        <translation>Ručné riadenie zap. / vyp.</translation>
    </message>
    <message>
        <source>Next vehicle</source>
        <translation>Ďalší dron</translation>
    </message>
    <message>
        <source>Previous vehicle</source>
        <translation>Predchádzajúci dron</translation>
    </message>
</context>
<context>
    <name>ns::station::MappingEditorModel</name>
    <message>
        <source>cancelled</source>
        <translation>zrušené</translation>
    </message>
    <message>
        <source>%1 is the e-stop input; pick another for %2</source>
        <translation>%1 je vstup pre E-STOP; pre %2 vyberte iný</translation>
    </message>
    <message>
        <source>%1 → %2</source>
        <translation>%1 → %2</translation>
    </message>
    <message>
        <source>; now unbound: %1</source>
        <translation>; teraz nepriradené: %1</translation>
    </message>
    <message>
        <source>the e-stop must stay bound; bind it to another input instead</source>
        <translation>E-STOP musí zostať priradený; priraďte ho radšej inému vstupu</translation>
    </message>
    <message>
        <source>%1 and %2 share %3</source>
        <translation>%1 a %2 zdieľajú %3</translation>
    </message>
    <message>
        <source>move the stick the positive way…</source>
        <translation>pohnite páčkou v kladnom smere…</translation>
    </message>
    <message>
        <source>press a button…</source>
        <translation>stlačte tlačidlo…</translation>
    </message>
    <message>
        <source>Action</source>
        <translation>Akcia</translation>
    </message>
    <message>
        <source>Input</source>
        <translation>Vstup</translation>
    </message>
    <message>
        <source>Invert</source>
        <translation>Invertovať</translation>
    </message>
    <message>
        <source>Deadband</source>
        <translation>Mŕtve pásmo</translation>
    </message>
    <message>
        <source>Expo</source>
        <translation>Expo</translation>
    </message>
    <message>
        <source> (inverted)</source>
        <translation> (invertované)</translation>
    </message>
</context>
<context>
    <name>ns::ui::TrajectoryPanel</name>
    <message>
        <source>Trajectory</source>
        <translation>Trajektória</translation>
    </message>
    <message>
        <source>none loaded</source>
        <translation>žiadna načítaná</translation>
    </message>
    <message>
        <source>Open file…</source>
        <translation>Otvoriť súbor…</translation>
    </message>
    <message>
        <source>Unload</source>
        <translation>Uvoľniť</translation>
    </message>
    <message>
        <source>Generate</source>
        <translation>Vytvoriť</translation>
    </message>
    <message>
        <source>Figure-8</source>
        <translation>Osmička</translation>
    </message>
    <message>
        <source>Circle</source>
        <translation>Kruh</translation>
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
        <translation>Tvar</translation>
    </message>
    <message>
        <source>Size</source>
        <translation>Veľkosť</translation>
    </message>
    <message>
        <source>Peak speed</source>
        <translation>Najvyššia rýchlosť</translation>
    </message>
    <message>
        <source>Height</source>
        <translation>Výška</translation>
    </message>
    <message>
        <source>How it is flown</source>
        <translation>Ako sa letí</translation>
    </message>
    <message>
        <source>Above 1 slower, below 1 faster</source>
        <translation>Nad 1 pomalšie, pod 1 rýchlejšie</translation>
    </message>
    <message>
        <source>Relative (from where each vehicle hovers)</source>
        <translation>Relatívne (od miesta, kde dron visí)</translation>
    </message>
    <message>
        <source>Reversed</source>
        <translation>Obrátene</translation>
    </message>
    <message>
        <source>Time scale</source>
        <translation>Časová mierka</translation>
    </message>
    <message>
        <source>Check</source>
        <translation>Kontrola</translation>
    </message>
    <message>
        <source>Check the selection</source>
        <translation>Skontrolovať výber</translation>
    </message>
    <message>
        <source>Vehicle</source>
        <translation>Dron</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>Výsledok</translation>
    </message>
    <message>
        <source>Upload and start</source>
        <translation>Nahrať a spustiť</translation>
    </message>
    <message>
        <source>Upload to the selection</source>
        <translation>Nahrať do výberu</translation>
    </message>
    <message>
        <source>Start the selection</source>
        <translation>Spustiť výber</translation>
    </message>
    <message>
        <source>Start all (broadcast)</source>
        <translation>Spustiť všetky (broadcast)</translation>
    </message>
    <message>
        <source>Open a trajectory</source>
        <translation>Otvoriť trajektóriu</translation>
    </message>
    <message>
        <source>Trajectories (*.csv);;All files (*)</source>
        <translation>Trajektórie (*.csv);;Všetky súbory (*)</translation>
    </message>
    <message>
        <source>Open</source>
        <translation>Otvoriť</translation>
    </message>
    <message>
        <source>Upload</source>
        <translation>Nahrať</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Spustiť</translation>
    </message>
    <message>
        <source>%1: done</source>
        <translation>%1: hotovo</translation>
    </message>
    <message>
        <source>%1 refused: %2</source>
        <translation>%1 odmietnuté: %2</translation>
    </message>
    <message>
        <source>%1: %2 pieces, %3 s</source>
        <translation>%1: %2 úsekov, %3 s</translation>
    </message>
    <message>
        <source>pass</source>
        <translation>vyhovuje</translation>
    </message>
    <message>
        <source>fail: %1</source>
        <translation>nevyhovuje: %1</translation>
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
        <translation>v zozname nie je žiadny povolený dron</translation>
    </message>
    <message>
        <source>%1: no such vehicle in the roster</source>
        <translation>%1: taký dron v zozname nie je</translation>
    </message>
    <message>
        <source>%1: no such (enabled) vehicle</source>
        <translation>%1: taký (povolený) dron neexistuje</translation>
    </message>
    <message>
        <source>%1: disabled in the roster</source>
        <translation>%1: v zozname vypnutý</translation>
    </message>
    <message>
        <source>%1: %P</source>
        <translation>%1: %P</translation>
    </message>
    <message>
        <source>%1: no link</source>
        <translation>%1: bez spojenia</translation>
    </message>
    <message>
        <source>%1: not connected (%P)</source>
        <translation>%1: nepripojený (%P)</translation>
    </message>
    <message>
        <source>%1: %P, not on the ground</source>
        <translation>%1: %P, nie je na zemi</translation>
    </message>
    <message>
        <source>%1: %P, not hovering</source>
        <translation>%1: %P, nevznáša sa</translation>
    </message>
    <message>
        <source>%1: not tracked by the motion capture</source>
        <translation>%1: motion capture ho nesleduje</translation>
    </message>
    <message>
        <source>e-stopped — reboot it first</source>
        <translation>zastavený E-STOP — najprv ho reštartujte</translation>
    </message>
    <message>
        <source>link lost</source>
        <translation>spojenie stratené</translation>
    </message>
    <message>
        <source>link lost (%1)</source>
        <translation>spojenie stratené (%1)</translation>
    </message>
    <message>
        <source>no reports from it for %1 s — connect it again</source>
        <translation>žiadne hlásenia už %1 s — pripojte ho znova</translation>
    </message>
    <message>
        <source>take-off height %1 m is outside the flight bounds</source>
        <translation>výška vzletu %1 m je mimo letových hraníc</translation>
    </message>
    <message>
        <source>take-off refused: %P</source>
        <translation>vzlet odmietnutý: %P</translation>
    </message>
    <message>
        <source>taking off to %1 m</source>
        <translation>vzlieta do %1 m</translation>
    </message>
    <message>
        <source>go-to without targets</source>
        <translation>presun bez cieľov</translation>
    </message>
    <message>
        <source>go-to refused: %P</source>
        <translation>presun odmietnutý: %P</translation>
    </message>
    <message>
        <source>go-to refused: %1 s is too short, the limits need %2 s</source>
        <translation>presun odmietnutý: %1 s je príliš málo, limity vyžadujú %2 s</translation>
    </message>
    <message>
        <source>%1: two targets</source>
        <translation>%1: dva ciele</translation>
    </message>
    <message>
        <source>%1: link lost — its watchdog holds, then lands it</source>
        <translation>%1: spojenie stratené — jeho watchdog ho podrží a potom ho nechá pristáť</translation>
    </message>
    <message>
        <source>%1: target outside the flight bounds</source>
        <translation>%1: cieľ je mimo letových hraníc</translation>
    </message>
    <message>
        <source>%1 and %2 would come within %3 m of each other (%4 s into the move)</source>
        <translation>%1 a %2 by sa k sebe priblížili na %3 m (%4 s od začiatku presunu)</translation>
    </message>
    <message>
        <source>%1 and %2 would come within %3 m of each other</source>
        <translation>%1 a %2 by sa k sebe priblížili na %3 m</translation>
    </message>
    <message>
        <source>go-to: %1 vehicle(s), %2 s</source>
        <translation>presun: %1 dronov, %2 s</translation>
    </message>
    <message>
        <source>formation: %P of %1</source>
        <translation>formácia: %P z %1</translation>
    </message>
    <message>
        <source>landing: %1</source>
        <translation>pristáva: %1</translation>
    </message>
    <message>
        <source>EMERGENCY STOP: all</source>
        <translation>NÚDZOVÉ ZASTAVENIE: všetky</translation>
    </message>
    <message>
        <source>EMERGENCY STOP: %1</source>
        <translation>NÚDZOVÉ ZASTAVENIE: %1</translation>
    </message>
    <message>
        <source>the manual pilot flies %1 already</source>
        <translation>ručný pilot už riadi %1</translation>
    </message>
    <message>
        <source>the manual pilot flies nothing</source>
        <translation>ručný pilot neriadi nič</translation>
    </message>
    <message>
        <source>manual pilot engaged</source>
        <translation>ručný pilot zapnutý</translation>
    </message>
    <message>
        <source>manual pilot: centre the sticks to engage</source>
        <translation>ručný pilot: na zapnutie vycentrujte páky</translation>
    </message>
    <message>
        <source>manual pilot off</source>
        <translation>ručný pilot vypnutý</translation>
    </message>
    <message>
        <source>gamepad input back: manual pilot resumed</source>
        <translation>vstup z gamepadu je späť: ručný pilot pokračuje</translation>
    </message>
    <message>
        <source>gamepad input back: centre the sticks to resume</source>
        <translation>vstup z gamepadu je späť: na pokračovanie vycentrujte páky</translation>
    </message>
    <message>
        <source>gamepad input stale: holding position</source>
        <translation>vstup z gamepadu zastaral: drží polohu</translation>
    </message>
    <message>
        <source>in the air without a link: its watchdog holds, then lands</source>
        <translation>vo vzduchu bez spojenia: jeho watchdog ho podrží a potom pristane</translation>
    </message>
    <message>
        <source>airborne, hovering</source>
        <translation>vo vzduchu, vznáša sa</translation>
    </message>
    <message>
        <source>take-off did not complete (vehicle state %1)</source>
        <translation>vzlet sa nedokončil (stav dronu %1)</translation>
    </message>
    <message>
        <source>landed</source>
        <translation>pristál</translation>
    </message>
    <message>
        <source>no touch-down yet, asking again</source>
        <translation>zatiaľ nedosadol, žiada znova</translation>
    </message>
    <message>
        <source>touch-down not confirmed; assuming it is down</source>
        <translation>dosadnutie nepotvrdené; predpokladá sa, že je dole</translation>
    </message>
    <message>
        <source>down (its watchdog landed it)</source>
        <translation>dole (pristál ho jeho watchdog)</translation>
    </message>
    <message>
        <source>taking off by itself after the outage (a stale setpoint?): landing it</source>
        <translation>po výpadku vzlieta sám (zastaraný setpoint?): pristáva</translation>
    </message>
    <message>
        <source>airborne after an outage its watchdog should have ended: landing it</source>
        <translation>vo vzduchu po výpadku, ktorý mal jeho watchdog ukončiť: pristáva</translation>
    </message>
    <message>
        <source>link back in time: hovering again</source>
        <translation>spojenie včas späť: znova sa vznáša</translation>
    </message>
    <message>
        <source>connecting to %1</source>
        <translation>pripája sa k %1</translation>
    </message>
    <message>
        <source>reconnecting to %1</source>
        <translation>znova sa pripája k %1</translation>
    </message>
    <message>
        <source>rebooted: connecting again</source>
        <translation>reštartovaný: znova sa pripája</translation>
    </message>
    <message>
        <source>connect failed: %1</source>
        <translation>pripojenie zlyhalo: %1</translation>
    </message>
    <message>
        <source>%1: still connecting</source>
        <translation>%1: ešte sa pripája</translation>
    </message>
    <message>
        <source>parameter TOC: %1 entries</source>
        <translation>TOC parametrov: %1 položiek</translation>
    </message>
    <message>
        <source>parameter TOC: %1 entries (from the cache)</source>
        <translation>TOC parametrov: %1 položiek (z vyrovnávacej pamäte)</translation>
    </message>
    <message>
        <source>log TOC: %1 variables</source>
        <translation>TOC logu: %1 premenných</translation>
    </message>
    <message>
        <source>log TOC: %1 variables (from the cache)</source>
        <translation>TOC logu: %1 premenných (z vyrovnávacej pamäte)</translation>
    </message>
    <message>
        <source>not in the log TOC, not logged: %1</source>
        <translation>nie je v TOC logu, nezaznamenáva sa: %1</translation>
    </message>
    <message>
        <source>connected (no telemetry)</source>
        <translation>pripojený (bez telemetrie)</translation>
    </message>
    <message>
        <source>connected</source>
        <translation>pripojený</translation>
    </message>
    <message>
        <source>link back</source>
        <translation>spojenie späť</translation>
    </message>
    <message>
        <source>vehicle clock restarted (reboot?)</source>
        <translation>hodiny dronu začali odznova (reštart?)</translation>
    </message>
    <message>
        <source>%1: not on a radio link (reboot it by hand)</source>
        <translation>%1: nie je na rádiovom spojení (reštartujte ho ručne)</translation>
    </message>
    <message>
        <source>%1: %P — land it first (a reboot stops the motors)</source>
        <translation>%1: %P — najprv ho nechajte pristáť (reštart zastaví motory)</translation>
    </message>
    <message>
        <source>reboot refused: %P</source>
        <translation>reštart odmietnutý: %P</translation>
    </message>
    <message>
        <source>rebooting</source>
        <translation>reštartuje sa</translation>
    </message>
    <message>
        <source>console: %1</source>
        <translation>konzola: %1</translation>
    </message>
    <message>
        <source>%1: %2: %3</source>
        <translation>%1: %2: %3</translation>
    </message>
    <message>
        <source>%1: reading the parameters: %2</source>
        <translation>%1: čítanie parametrov: %2</translation>
    </message>
    <message>
        <source>%1: no parameter table yet (not connected?)</source>
        <translation>%1: zatiaľ bez tabuľky parametrov (nepripojený?)</translation>
    </message>
    <message>
        <source>trajectory: %1, %2 pieces</source>
        <translation>trajektória: %1, %2 úsekov</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>no %1: %2</source>
        <translation>žiadny tvar %1: %2</translation>
    </message>
    <message>
        <source>the trajectory&apos;s height must be above the ground</source>
        <translation>výška trajektórie musí byť nad zemou</translation>
    </message>
    <message>
        <source>trajectory unloaded</source>
        <translation>trajektória uvoľnená</translation>
    </message>
    <message>
        <source>upload refused: no trajectory loaded</source>
        <translation>nahratie odmietnuté: nie je načítaná žiadna trajektória</translation>
    </message>
    <message>
        <source>upload refused: %P</source>
        <translation>nahratie odmietnuté: %P</translation>
    </message>
    <message>
        <source>%1: an upload is running</source>
        <translation>%1: nahrávanie prebieha</translation>
    </message>
    <message>
        <source>%1: flying a trajectory</source>
        <translation>%1: letí trajektóriu</translation>
    </message>
    <message>
        <source>uploading the trajectory to %1 vehicle(s)</source>
        <translation>nahráva sa trajektória do %1 dronov</translation>
    </message>
    <message>
        <source>trajectory uploaded and defined</source>
        <translation>trajektória nahratá a definovaná</translation>
    </message>
    <message>
        <source>trajectory upload failed: %1</source>
        <translation>nahratie trajektórie zlyhalo: %1</translation>
    </message>
    <message>
        <source>start refused: no trajectory loaded</source>
        <translation>štart odmietnutý: nie je načítaná žiadna trajektória</translation>
    </message>
    <message>
        <source>start refused: %P</source>
        <translation>štart odmietnutý: %P</translation>
    </message>
    <message>
        <source>start refused: %1</source>
        <translation>štart odmietnutý: %1</translation>
    </message>
    <message>
        <source>%1: this trajectory is not uploaded to it</source>
        <translation>%1: táto trajektória doň nie je nahratá</translation>
    </message>
    <message>
        <source>trajectory started: %1</source>
        <translation>trajektória spustená: %1</translation>
    </message>
    <message>
        <source>trajectory started: %1 (broadcast)</source>
        <translation>trajektória spustená: %1 (broadcast)</translation>
    </message>
    <message>
        <source>trajectory not started: %1; hovering</source>
        <translation>trajektória sa nespustila: %1; vznáša sa</translation>
    </message>
    <message>
        <source>a step test is running already (%1)</source>
        <translation>skokový test už prebieha (%1)</translation>
    </message>
    <message>
        <source>step test refused: %1 is still moving to its hover point</source>
        <translation>skokový test odmietnutý: %1 sa ešte presúva do bodu vznášania</translation>
    </message>
    <message>
        <source>step test refused: %1: %P, not hovering</source>
        <translation>skokový test odmietnutý: %1: %P, nevznáša sa</translation>
    </message>
    <message>
        <source>step test refused: amplitude must be 0.01–2 m and the hold 0.5–20 s</source>
        <translation>skokový test odmietnutý: amplitúda musí byť 0,01–2 m a výdrž 0,5–20 s</translation>
    </message>
    <message>
        <source>step test refused: %1: not tracked by the motion capture</source>
        <translation>skokový test odmietnutý: %1: motion capture ho nesleduje</translation>
    </message>
    <message>
        <source>step test refused: %P</source>
        <translation>skokový test odmietnutý: %P</translation>
    </message>
    <message>
        <source>step test refused: the stepped point is outside the bounds</source>
        <translation>skokový test odmietnutý: cieľový bod skoku je mimo hraníc</translation>
    </message>
    <message>
        <source>no step test is running</source>
        <translation>žiadny skokový test neprebieha</translation>
    </message>
    <message>
        <source>step test: %1 m on %2, %3 s each way</source>
        <translation>skokový test: %1 m v osi %2, %3 s každým smerom</translation>
    </message>
    <message>
        <source>step test: %1</source>
        <translation>skokový test: %1</translation>
    </message>
    <message>
        <source>step test: rise %1 s, overshoot %2 %, settling %3 s, RMSE %4 m</source>
        <translation>skokový test: nábeh %1 s, prekmit %2 %, ustálenie %3 s, RMSE %4 m</translation>
    </message>
    <message>
        <source>extra telemetry: %1 is not connected</source>
        <translation>ďalšia telemetria: %1 nie je pripojený</translation>
    </message>
    <message>
        <source>extra telemetry: %1 has no %2 in its log TOC</source>
        <translation>ďalšia telemetria: %1 nemá %2 v TOC logu</translation>
    </message>
    <message>
        <source>extra telemetry: no variables, or a period below 10 ms</source>
        <translation>ďalšia telemetria: žiadne premenné alebo perióda pod 10 ms</translation>
    </message>
    <message>
        <source>extra telemetry: %1: %2</source>
        <translation>ďalšia telemetria: %1: %2</translation>
    </message>
    <message>
        <source>marker calibration: no vehicle %1</source>
        <translation>kalibrácia značiek: žiadny dron %1</translation>
    </message>
    <message>
        <source>marker calibration: not a unit quaternion</source>
        <translation>kalibrácia značiek: nie je jednotkový kvaternión</translation>
    </message>
    <message>
        <source>marker calibration: %1 is not a radio vehicle; put the q_bm in the roster and restart the station</source>
        <translation>kalibrácia značiek: %1 nie je rádiový dron; zapíšte q_bm do zoznamu a reštartujte stanicu</translation>
    </message>
    <message>
        <source>marker calibration: this station does not apply q_bm (StationConfig::applyMarkerCalibration is off)</source>
        <translation>kalibrácia značiek: táto stanica q_bm neuplatňuje (StationConfig::applyMarkerCalibration je vypnuté)</translation>
    </message>
    <message>
        <source>marker calibration applied by the station</source>
        <translation>kalibráciu značiek uplatňuje stanica</translation>
    </message>
    <message>
        <source>%1 not connected: its calib.qbm* are zeroed at the next connect</source>
        <translation>%1 nepripojený: jeho calib.qbm* sa vynulujú pri ďalšom pripojení</translation>
    </message>
    <message>
        <source>%1: writing %2 failed; the vehicle may apply q_bm again</source>
        <translation>%1: zápis %2 zlyhal; dron môže q_bm uplatniť znova</translation>
    </message>
    <message>
        <source>%1: writing %2 failed</source>
        <translation>%1: zápis %2 zlyhal</translation>
    </message>
    <message>
        <source>%1: no such enabled vehicle</source>
        <translation>%1: taký povolený dron neexistuje</translation>
    </message>
    <message>
        <source>%1: two paths, or an empty one</source>
        <translation>%1: dve dráhy alebo prázdna dráha</translation>
    </message>
    <message>
        <source>%1: the path does not start where it hovers</source>
        <translation>%1: dráha nezačína tam, kde sa vznáša</translation>
    </message>
    <message>
        <source>%1: the path leaves the flight bounds or is too fast</source>
        <translation>%1: dráha opúšťa letové hranice alebo je príliš rýchla</translation>
    </message>
    <message>
        <source>calibration motion refused: %P</source>
        <translation>kalibračný pohyb odmietnutý: %P</translation>
    </message>
    <message>
        <source>calibration: no vehicles</source>
        <translation>kalibrácia: žiadne drony</translation>
    </message>
    <message>
        <source>calibration: at most 32 vehicles at a time</source>
        <translation>kalibrácia: najviac 32 dronov naraz</translation>
    </message>
    <message>
        <source>calibration: no enabled vehicle %1</source>
        <translation>kalibrácia: žiadny povolený dron %1</translation>
    </message>
    <message>
        <source>calibration: %1 is not connected</source>
        <translation>kalibrácia: %1 nie je pripojený</translation>
    </message>
    <message>
        <source>calibration: %1 must be on the ground (it is %P)</source>
        <translation>kalibrácia: %1 musí byť na zemi (je: %P)</translation>
    </message>
    <message>
        <source>calibration: the motion capture does not see %1</source>
        <translation>kalibrácia: motion capture nevidí %1</translation>
    </message>
    <message>
        <source>calibration: already started</source>
        <translation>kalibrácia: už beží</translation>
    </message>
    <message>
        <source>calibration: nothing to calibrate</source>
        <translation>kalibrácia: nie je čo kalibrovať</translation>
    </message>
    <message>
        <source>calibration: no result to accept</source>
        <translation>kalibrácia: žiadny výsledok na prijatie</translation>
    </message>
    <message>
        <source>calibration: nothing valid to apply</source>
        <translation>kalibrácia: nič platné na uplatnenie</translation>
    </message>
    <message>
        <source>idle</source>
        <translation>nečinný</translation>
    </message>
    <message>
        <source>waiting for the link</source>
        <translation>čaká na spojenie</translation>
    </message>
    <message>
        <source>parameter TOC %1/%2</source>
        <translation>TOC parametrov %1/%2</translation>
    </message>
    <message>
        <source>configuring</source>
        <translation>nastavuje sa</translation>
    </message>
    <message>
        <source>log TOC %1/%2</source>
        <translation>TOC logu %1/%2</translation>
    </message>
    <message>
        <source>log blocks %1/%2</source>
        <translation>bloky logu %1/%2</translation>
    </message>
    <message>
        <source>ready</source>
        <translation>pripravený</translation>
    </message>
    <message>
        <source>failed: %1</source>
        <translation>zlyhalo: %1</translation>
    </message>
    <message>
        <source>grounded</source>
        <translation>na zemi</translation>
    </message>
    <message>
        <source>taking off</source>
        <translation>vzlieta</translation>
    </message>
    <message>
        <source>hovering</source>
        <translation>vznáša sa</translation>
    </message>
    <message>
        <source>moving</source>
        <translation>presúva sa</translation>
    </message>
    <message>
        <source>landing</source>
        <translation>pristáva</translation>
    </message>
    <message>
        <source>touchdown</source>
        <translation>dosadá</translation>
    </message>
    <message>
        <source>manual</source>
        <translation>ručne</translation>
    </message>
    <message>
        <source>trajectory</source>
        <translation>trajektória</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>zastavený</translation>
    </message>
    <message>
        <source>grid</source>
        <translation>mriežka</translation>
    </message>
    <message>
        <source>circle</source>
        <translation>kruh</translation>
    </message>
    <message>
        <source>line</source>
        <translation>čiara</translation>
    </message>
</context>
<context>
    <name>ns::ui::ConsoleSession</name>
    <message>
        <source>Could not load the swarm file %1 (line %2, field &apos;%3&apos;): %4
Running the built-in simulated swarm instead.</source>
        <translation>Súbor roja %1 sa nepodarilo načítať (riadok %2, pole &apos;%3&apos;): %4
Namiesto neho beží vstavaný simulovaný roj.</translation>
    </message>
    <message>
        <source>Could not load the swarm file %1: %2
Running the built-in simulated swarm instead.</source>
        <translation>Súbor roja %1 sa nepodarilo načítať: %2
Namiesto neho beží vstavaný simulovaný roj.</translation>
    </message>
    <message>
        <source>Cannot open the Crazyradio for %1: %2</source>
        <translation>Crazyradio pre %1 sa nedá otvoriť: %2</translation>
    </message>
    <message>
        <source>
If a Crazyradio is plugged in, check `lsusb` and the udev rule:
%1</source>
        <translation>
Ak je Crazyradio zapojené, skontrolujte `lsusb` a pravidlo udev:
%1</translation>
    </message>
    <message>
        <source>Cannot reach the swarm of %1: %2</source>
        <translation>Roj zo súboru %1 je nedosiahnuteľný: %2</translation>
    </message>
    <message>
        <source>
Simulating the roster&apos;s %1 vehicle(s) instead.</source>
        <translation>
Namiesto toho sa simuluje %1 dronov zo zoznamu.</translation>
    </message>
    <message>
        <source>built-in simulated swarm, %1 vehicles</source>
        <translation>vstavaný simulovaný roj, %1 dronov</translation>
    </message>
    <message>
        <source>Motion capture (%1) is not running: %2</source>
        <translation>Motion capture (%1) nebeží: %2</translation>
    </message>
    <message>
        <source>%1, %2 vehicles</source>
        <translation>%1, %2 dronov</translation>
    </message>
</context>
<context>
    <name>ns::ui::EventLogDock</name>
    <message>
        <source>Event log</source>
        <translation>Denník udalostí</translation>
    </message>
    <message>
        <source>Console of %1</source>
        <translation>Konzola %1</translation>
    </message>
</context>
<context>
    <name>ns::ui::EventLogModel</name>
    <message>
        <source>event</source>
        <translation>udalosť</translation>
    </message>
    <message>
        <source>refusal</source>
        <translation>odmietnutie</translation>
    </message>
    <message>
        <source>console</source>
        <translation>konzola</translation>
    </message>
    <message>
        <source>command result</source>
        <translation>výsledok príkazu</translation>
    </message>
    <message>
        <source>t (s)</source>
        <translation>t (s)</translation>
    </message>
    <message>
        <source>Vehicle</source>
        <translation>Dron</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>Druh</translation>
    </message>
    <message>
        <source>Message</source>
        <translation>Správa</translation>
    </message>
</context>
<context>
    <name>ns::ui::EventLogView</name>
    <message>
        <source>All vehicles</source>
        <translation>Všetky drony</translation>
    </message>
    <message>
        <source>All kinds</source>
        <translation>Všetky druhy</translation>
    </message>
    <message>
        <source>Search</source>
        <translation>Hľadať</translation>
    </message>
    <message>
        <source>Older entries dropped: %1 (the log keeps the newest %2).</source>
        <translation>Zahodené staršie záznamy: %1 (denník uchováva najnovších %2).</translation>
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
        <translation>Uložiť</translation>
    </message>
    <message>
        <source>Save All</source>
        <translation>Uložiť všetko</translation>
    </message>
    <message>
        <source>Open</source>
        <translation>Otvoriť</translation>
    </message>
    <message>
        <source>&amp;Yes</source>
        <translation>&amp;Áno</translation>
    </message>
    <message>
        <source>Yes to &amp;All</source>
        <translation>Áno pre &amp;všetky</translation>
    </message>
    <message>
        <source>&amp;No</source>
        <translation>&amp;Nie</translation>
    </message>
    <message>
        <source>N&amp;o to All</source>
        <translation>Nie pre vš&amp;etky</translation>
    </message>
    <message>
        <source>Abort</source>
        <translation>Prerušiť</translation>
    </message>
    <message>
        <source>Retry</source>
        <translation>Skúsiť znova</translation>
    </message>
    <message>
        <source>Ignore</source>
        <translation>Ignorovať</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Zavrieť</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Zrušiť</translation>
    </message>
    <message>
        <source>Discard</source>
        <translation>Zahodiť</translation>
    </message>
    <message>
        <source>Help</source>
        <translation>Pomocník</translation>
    </message>
    <message>
        <source>Apply</source>
        <translation>Použiť</translation>
    </message>
    <message>
        <source>Reset</source>
        <translation>Obnoviť</translation>
    </message>
    <message>
        <source>Restore Defaults</source>
        <translation>Obnoviť predvolené</translation>
    </message>
</context>
<context>
    <name>ns::ui::RecordedEventsDock</name>
    <message>
        <source>Events</source>
        <translation>Udalosti</translation>
    </message>
</context>
<context>
    <name>ns::ui::SimFaultsMenu</name>
    <message>
        <source>&amp;Simulation</source>
        <translation>&amp;Simulácia</translation>
    </message>
    <message>
        <source>&amp;Hide from the cameras for 0.5 s</source>
        <translation>&amp;Skryť pred kamerami na 0,5 s</translation>
    </message>
    <message>
        <source>Simulation: %1 vehicle(s) hidden from the cameras for 0.5 s</source>
        <translation>Simulácia: %1 dron(ov) skrytých pred kamerami na 0,5 s</translation>
    </message>
    <message>
        <source>&amp;Cut the radio link</source>
        <translation>&amp;Prerušiť rádiové spojenie</translation>
    </message>
    <message>
        <source>Simulation: radio link of %1 vehicle(s) cut</source>
        <translation>Simulácia: rádiové spojenie %1 dron(ov) prerušené</translation>
    </message>
    <message>
        <source>&amp;Restore the radio link</source>
        <translation>&amp;Obnoviť rádiové spojenie</translation>
    </message>
    <message>
        <source>Simulation: radio link of %1 vehicle(s) restored</source>
        <translation>Simulácia: rádiové spojenie %1 dron(ov) obnovené</translation>
    </message>
</context>
<context>
    <name>ns::widgets</name>
    <message>
        <source>Attitude</source>
        <translation>Orientácia</translation>
    </message>
    <message>
        <source>Torque and torque disturbance</source>
        <translation>Moment a momentová porucha</translation>
    </message>
    <message>
        <source>thrust</source>
        <translation>ťah</translation>
    </message>
</context>
<context>
    <name>ns::ui::LogConfigDialog</name>
    <message>
        <source>Plot log variables</source>
        <translation>Graf premenných logu</translation>
    </message>
    <message>
        <source>Search variables (name, unit or description)</source>
        <translation>Hľadať premenné (názov, jednotka alebo popis)</translation>
    </message>
    <message>
        <source>Variable</source>
        <translation>Premenná</translation>
    </message>
    <message>
        <source>Type</source>
        <translation>Typ</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Jednotka</translation>
    </message>
    <message>
        <source>Description</source>
        <translation>Popis</translation>
    </message>
    <message>
        <source>%1 Hz</source>
        <translation>%1 Hz</translation>
    </message>
    <message>
        <source>Rate</source>
        <translation>Frekvencia</translation>
    </message>
    <message>
        <source>Vehicles</source>
        <translation>Drony</translation>
    </message>
    <message>
        <source>Tick the variables to plot.</source>
        <translation>Zaškrtnite premenné, ktoré sa majú zobraziť.</translation>
    </message>
    <message>
        <source>A variable is larger than a log block can carry.</source>
        <translation>Premenná je väčšia, než unesie blok logu.</translation>
    </message>
    <message>
        <source>Log blocks per vehicle: %1 (%2 variables at %3 Hz; vehicles: %4).</source>
        <translation>Bloky logu na dron: %1 (%2 premenných pri %3 Hz; drony: %4).</translation>
    </message>
</context>
<context>
    <name>ns::ui::PlotDocks</name>
    <message>
        <source>Plot log variables</source>
        <translation>Graf premenných logu</translation>
    </message>
    <message>
        <source>No vehicle has sent its log TOC yet: connect one first.</source>
        <translation>Zatiaľ žiadny dron neposlal obsah svojho logu: najprv jeden pripojte.</translation>
    </message>
</context>
<context>
    <name>ns::ui::FormationDialog</name>
    <!-- roster, layout and dialogs (br-wtC1) -->
    <message numerus="yes">
        <source>Formation — %n vehicle(s)</source>
        <translation>
            <numerusform>Formácia — %n dron</numerusform>
            <numerusform>Formácia — %n drony</numerusform>
            <numerusform>Formácia — %n dronov</numerusform>
        </translation>
    </message>
    <message>
        <source>Grid</source>
        <translation>Mriežka</translation>
    </message>
    <message>
        <source>Circle</source>
        <translation>Kruh</translation>
    </message>
    <message>
        <source>Line</source>
        <translation>Čiara</translation>
    </message>
    <message>
        <source>Shape</source>
        <translation>Tvar</translation>
    </message>
    <message>
        <source>Centre x (m)</source>
        <translation>Stred x (m)</translation>
    </message>
    <message>
        <source>Centre y (m)</source>
        <translation>Stred y (m)</translation>
    </message>
    <message>
        <source>Height (m)</source>
        <translation>Výška (m)</translation>
    </message>
    <message>
        <source>Spacing (m)</source>
        <translation>Rozostup (m)</translation>
    </message>
    <message>
        <source>Radius (m)</source>
        <translation>Polomer (m)</translation>
    </message>
    <message>
        <source>as small as the spacing allows</source>
        <translation>najmenší, aký rozostup dovolí</translation>
    </message>
    <message>
        <source>Rotation (°)</source>
        <translation>Otočenie (°)</translation>
    </message>
    <message numerus="yes">
        <source>%n vehicle(s) on a circle, at least the spacing apart.</source>
        <translation>
            <numerusform>%n dron na kruhu, najmenej rozostup od seba.</numerusform>
            <numerusform>%n drony na kruhu, najmenej rozostup od seba.</numerusform>
            <numerusform>%n dronov na kruhu, najmenej rozostup od seba.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n vehicle(s), the spacing apart.</source>
        <translation>
            <numerusform>%n dron, rozostup od seba.</numerusform>
            <numerusform>%n drony, rozostup od seba.</numerusform>
            <numerusform>%n dronov, rozostup od seba.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ns::ui::GoToDialog</name>
    <!-- roster, layout and dialogs (br-wtC1) -->
    <message>
        <source>Go to — %1</source>
        <translation>Presun — %1</translation>
    </message>
    <message>
        <source>Relative: move by, from where each vehicle is</source>
        <translation>Relatívne: posunúť o, odkiaľ je každý dron</translation>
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
        <translation>Otočiť na kurz (°)</translation>
    </message>
    <message>
        <source>Turn by yaw (°)</source>
        <translation>Otočiť o kurz (°)</translation>
    </message>
    <message numerus="yes">
        <source>Each of the %n vehicle(s) moves by the offset.</source>
        <translation>
            <numerusform>%n dron sa posunie o posun.</numerusform>
            <numerusform>Každý z %n dronov sa posunie o posun.</numerusform>
            <numerusform>Každý z %n dronov sa posunie o posun.</numerusform>
        </translation>
    </message>
    <message>
        <source>Absolute position in the mocap frame.</source>
        <translation>Absolútna poloha v súradniciach mocapu.</translation>
    </message>
</context>
<context>
    <name>ns::ui::MainWindow</name>
    <message>
        <source>Log variables…</source>
        <translation>Premenné logu…</translation>
    </message>
</context>
<context>
    <name>ns::ui::LogViewerWindow</name>
    <message>
        <source>No series on the panels to export.</source>
        <translation>Na paneloch nie sú žiadne rady na export.</translation>
    </message>
    <!-- roster, layout and dialogs (br-wtC1) -->
    <message>
        <source>no vehicle for a go-to</source>
        <translation>žiadny dron na presun</translation>
    </message>
    <message>
        <source>Commands go to: all %1</source>
        <translation>Príkazy idú: všetkým %1</translation>
    </message>
    <message>
        <source>Nothing or every vehicle is selected: commands go to the whole swarm. Select rows (N, P, click) to narrow them.</source>
        <translation>Nie je vybraný žiadny alebo sú vybrané všetky drony: príkazy idú celému roju. Výberom riadkov (N, P, kliknutie) ich zúžite.</translation>
    </message>
    <message>
        <source>Commands go to: %1 (%2 of %3)</source>
        <translation>Príkazy idú: %1 (%2 z %3)</translation>
    </message>
</context>
<context>
    <name>ns::widgets</name>
    <!-- roster, layout and dialogs (br-wtC1) -->
    <message>
        <source>Roster settings not applied:</source>
        <translation>Nastavenia zo zoznamu nepoužité:</translation>
    </message>
    <message numerus="yes">
        <source>%n roster setting(s) not set — see tooltip</source>
        <translation>
            <numerusform>%n nastavenie zo zoznamu nenastavené — pozri tip</numerusform>
            <numerusform>%n nastavenia zo zoznamu nenastavené — pozri tip</numerusform>
            <numerusform>%n nastavení zo zoznamu nenastavených — pozri tip</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ns::widgets::CalibrationWizard</name>
    <!-- roster, layout and dialogs (br-wtC1) -->
    <message>
        <source>q_bm [w, x, y, z] · angle</source>
        <translation>q_bm [w, x, y, z] · uhol</translation>
    </message>
    <message>
        <source>q_bm [w, x, y, z]; roll %1, pitch %2, yaw %3</source>
        <translation>q_bm [w, x, y, z]; klopenie %1, sklon %2, kurz %3</translation>
    </message>
</context>
<context>
    <name>ns::widgets::ParamTreeModel</name>
    <!-- roster, layout and dialogs (br-wtC1) -->
    <message>
        <source>Set at connect by the roster's firmware_params (%1): %2</source>
        <translation>Nastavené pri pripojení z firmware_params zoznamu (%1): %2</translation>
    </message>
    <message>
        <source>Roster</source>
        <translation>Zoznam</translation>
    </message>
</context>
<context>
    <name>ns::widgets::SwarmTableModel</name>
    <!-- roster, layout and dialogs (br-wtC1) -->
    <message>
        <source>Connect failed: %1</source>
        <translation>Pripojenie zlyhalo: %1</translation>
    </message>
    <message>
        <source>Battery warning at %1 V, critical at %2 V (roster)</source>
        <translation>Batéria: varovanie pri %1 V, kritická pri %2 V (zoznam)</translation>
    </message>
</context>
<context>
    <name>ns::ui::RosterTableModel</name>
    <!-- roster, layout and dialogs (br-wtC1) -->
    <message>
        <source>From the file</source>
        <translation>Zo súboru</translation>
    </message>
    <message>
        <source>battery %1 / %2 V</source>
        <translation>batéria %1 / %2 V</translation>
    </message>
    <message numerus="yes">
        <source>%n firmware_params</source>
        <translation>
            <numerusform>%n firmware_params</numerusform>
            <numerusform>%n firmware_params</numerusform>
            <numerusform>%n firmware_params</numerusform>
        </translation>
    </message>
    <message>
        <source>Set by the file (all &lt; robot type &lt; robot); written at connect, kept on save:</source>
        <translation>Nastavené súborom (all &lt; typ robota &lt; robot); zapísané pri pripojení, zachované pri uložení:</translation>
    </message>
</context>
<context>
    <name>ns::ui::ConsoleSession</name>
    <message>
        <source>Only a real swarm&apos;s motion capture can be changed.</source>
        <translation>Zmeniť sa dá len motion capture skutočného roja.</translation>
    </message>
    <message>
        <source>Cannot replay %1: %2
Running the built-in simulated swarm instead.</source>
        <translation>%1 sa nedá prehrať: %2
Namiesto toho beží vstavaný simulovaný roj.</translation>
    </message>
    <message>
        <source>Replaying the motion capture of %1: the poses are from a recording. No radio is open, nothing is sent to the vehicles, and take-off is refused.</source>
        <translation>Prehráva sa motion capture z %1: pózy sú zo záznamu. Žiadne rádio nie je otvorené, dronom sa nič neposiela a vzlet je odmietnutý.</translation>
    </message>
    <message>
        <source>replay of %1, %2 vehicles (poses from a recording)</source>
        <translation>prehrávanie %1, %2 dronov (pózy zo záznamu)</translation>
    </message>
</context>
<context>
    <name>ns::ui::ReplayOptions</name>
    <message>
        <source>Replay the motion capture of a flight log into the console, at its recorded pace: the log&apos;s vehicles (or --roster&apos;s), no radio, nothing flies.</source>
        <translation>Prehrá motion capture letového záznamu do konzoly v zaznamenanom tempe: drony zo záznamu (alebo z --roster), bez rádia, nič neletí.</translation>
    </message>
    <message>
        <source>With --mocap-replay: times the recorded pace (0.01..100, default 1).</source>
        <translation>S --mocap-replay: násobok zaznamenaného tempa (0.01..100, predvolene 1).</translation>
    </message>
</context>
<context>
    <name>EngineMessage</name>
    <message>
        <source>firmware_params not set: %1</source>
        <translation>firmware_params nenastavené: %1</translation>
    </message>
    <message>
        <source>firmware_params: %1 set from the roster</source>
        <translation>firmware_params: %1 nastavených zo zoznamu</translation>
    </message>
</context>
<context>
    <name>ns::widgets</name>
    <message>
        <source>pose lost — descending blind; reboot (R) after</source>
        <translation>strata polohy — klesá naslepo; potom reštart (R)</translation>
    </message>
</context>
<context>
    <name>EngineMessage</name>
    <message>
        <source>replay: poses are from a recording; nothing is sent to the vehicles</source>
        <translation>prehrávanie: pózy sú zo záznamu; dronom sa nič neposiela</translation>
    </message>
</context>
<context>
    <name>ns::ui::MocapSettingsDialog</name>
    <message>
        <source>%1: &apos;%2&apos; is not an IPv4 address like 192.168.1.10 (no host names)</source>
        <translation>%1: „%2“ nie je IPv4 adresa ako 192.168.1.10 (bez názvov hostiteľov)</translation>
    </message>
    <message>
        <source>Server address</source>
        <translation>Adresa servera</translation>
    </message>
    <message>
        <source>Local interface</source>
        <translation>Lokálne rozhranie</translation>
    </message>
    <message>
        <source>Multicast group</source>
        <translation>Multicastová skupina</translation>
    </message>
    <message>
        <source>Multicast group: %1 is not a multicast address (224.0.0.0 to 239.255.255.255)</source>
        <translation>Multicastová skupina: %1 nie je multicastová adresa (224.0.0.0 až 239.255.255.255)</translation>
    </message>
    <message>
        <source>The command and data ports must differ (Motive: 1510 and 1511)</source>
        <translation>Príkazový a dátový port sa musia líšiť (Motive: 1510 a 1511)</translation>
    </message>
    <message>
        <source>Length unit: the scale must be above 0 and at most 1000</source>
        <translation>Jednotka dĺžky: mierka musí byť nad 0 a najviac 1000</translation>
    </message>
    <message>
        <source>Motion capture</source>
        <translation>Motion capture</translation>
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
        <translation>Z hore</translation>
    </message>
    <message>
        <source>Y up (Motive&apos;s default)</source>
        <translation>Y hore (predvolené v Motive)</translation>
    </message>
    <message>
        <source>metres</source>
        <translation>metre</translation>
    </message>
    <message>
        <source>centimetres</source>
        <translation>centimetre</translation>
    </message>
    <message>
        <source>millimetres</source>
        <translation>milimetre</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>Zdroj</translation>
    </message>
    <message>
        <source>Transmission</source>
        <translation>Prenos</translation>
    </message>
    <message>
        <source>Command port</source>
        <translation>Príkazový port</translation>
    </message>
    <message>
        <source>Data port</source>
        <translation>Dátový port</translation>
    </message>
    <message>
        <source>Up axis</source>
        <translation>Os nahor</translation>
    </message>
    <message>
        <source>Length unit</source>
        <translation>Jednotka dĺžky</translation>
    </message>
    <message>
        <source>VRPN port</source>
        <translation>VRPN port</translation>
    </message>
    <message>
        <source>Apply</source>
        <translation>Použiť</translation>
    </message>
    <message>
        <source>Save to roster</source>
        <translation>Uložiť do zoznamu</translation>
    </message>
    <message>
        <source>× %1 (the roster&apos;s scale)</source>
        <translation>× %1 (mierka zo zoznamu)</translation>
    </message>
    <message>
        <source>From %1 and the command line.</source>
        <translation>Z %1 a príkazového riadka.</translation>
    </message>
    <message>
        <source>The poses are replayed from a recording: there is no motion capture to set.</source>
        <translation>Pózy sa prehrávajú zo záznamu: nie je čo nastaviť.</translation>
    </message>
    <message>
        <source>The built-in simulated swarm gets its poses from the simulator: nothing to set here. Start nanoswarm with --roster FILE to use a lab&apos;s motion capture.</source>
        <translation>Vstavaný simulovaný roj dostáva pózy zo simulátora: tu nie je čo nastaviť. Pre motion capture laboratória spustite nanoswarm s --roster SÚBOR.</translation>
    </message>
    <message>
        <source>Motion capture restarted.</source>
        <translation>Motion capture reštartovaný.</translation>
    </message>
    <message>
        <source>Not saved: %1</source>
        <translation>Neuložené: %1</translation>
    </message>
    <message>
        <source>Saved to the motion_capture section of %1.</source>
        <translation>Uložené do sekcie motion_capture v %1.</translation>
    </message>
    <message>
        <source>No motion capture source.</source>
        <translation>Žiadny zdroj motion capture.</translation>
    </message>
    <message>
        <source>%1: %2 Hz, %3 frames</source>
        <translation>%1: %2 Hz, %3 snímok</translation>
    </message>
    <message>
        <source> (stopped)</source>
        <translation> (zastavený)</translation>
    </message>
    <message>
        <source>&amp;Motion capture…</source>
        <translation>&amp;Motion capture…</translation>
    </message>
</context>
<context>
    <name>ns::ui::MainWindow</name>
    <message>
        <source>no vehicle for a go-to</source>
        <translation>žiadny dron na presun</translation>
    </message>
    <message>
        <source>Commands go to: all %1</source>
        <translation>Príkazy idú: všetkým %1</translation>
    </message>
    <message>
        <source>Nothing or every vehicle is selected: commands go to the whole swarm. Select rows (N, P, click) to narrow them.</source>
        <translation>Nie je vybraný žiadny alebo sú vybrané všetky drony: príkazy idú celému roju. Vyberte riadky (N, P, kliknutie) na zúženie.</translation>
    </message>
    <message>
        <source>Commands go to: %1 (%2 of %3)</source>
        <translation>Príkazy idú: %1 (%2 z %3)</translation>
    </message>
</context>
</TS>
