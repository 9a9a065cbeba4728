<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="sk" sourcelanguage="en">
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
        <source>link lost — landing</source>
        <translation>spojenie stratené — pristáva</translation>
    </message>
    <message>
        <source>link lost — check power and radio</source>
        <translation>spojenie stratené — skontrolujte napájanie a rádio</translation>
    </message>
    <message>
        <source>locked — reboot</source>
        <translation>zamknutý — reštartujte</translation>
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
</context>
<context>
    <name>nsui::MainWindow</name>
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
        <source>%1 link lost</source>
        <translation>%1: spojenie stratené</translation>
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
</context>
<context>
    <name>station::AxisMonitorModel</name>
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
    <name>station::MappingEditorModel</name>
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
</context>
</TS>
