<?xml version='1.0' encoding='utf-8'?>
<TS version="2.1" language="de_DE">
<context>
    <name>mien::widgets::MainWindow</name>
    <message>
        <location filename="../widgets/main_window.cpp" line="33" />
        <location filename="../widgets/main_window.cpp" line="58" />
        <source>Mien</source>
        <translation>Mien</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="43" />
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="44" />
        <source>Stop the running job; the project stays as it was</source>
        <translation>Laufenden Auftrag anhalten; das Projekt bleibt unverändert</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="58" />
        <location filename="../widgets/main_window.cpp" line="151" />
        <source>Cancelled</source>
        <translation>Abgebrochen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="81" />
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="82" />
        <source>&amp;Open...</source>
        <translation>Ö&amp;ffnen...</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="83" />
        <source>Open mesh or scene</source>
        <translation>Netz oder Szene öffnen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="84" />
        <source>Meshes and scenes</source>
        <translation>Netze und Szenen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="88" />
        <source>Import a head mesh or scene (OBJ, glTF, FBX, DAE, PLY, STL, OFF)</source>
        <translation>Kopfnetz oder Szene importieren (OBJ, glTF, FBX, DAE, PLY, STL, OFF)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="89" />
        <source>Open &amp;Sample Head</source>
        <translation>&amp;Beispielkopf öffnen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="90" />
        <source>Show the built-in procedural sample head</source>
        <translation>Den eingebauten prozeduralen Beispielkopf zeigen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="91" />
        <source>&amp;Export...</source>
        <translation>&amp;Exportieren...</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="92" />
        <source>Ctrl+E</source>
        <translation>Ctrl+E</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="93" />
        <source>Write the scene as glTF/GLB, FBX, OBJ, PLY, STL or DAE</source>
        <translation>Die Szene als glTF/GLB, FBX, OBJ, PLY, STL oder DAE schreiben</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="95" />
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="98" />
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="99" />
        <source>&amp;Frame All</source>
        <translation>&amp;Alles einpassen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="101" />
        <source>&amp;Wireframe on Shaded</source>
        <translation>&amp;Drahtgitter über Schattierung</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="105" />
        <source>&amp;Orthographic</source>
        <translation>&amp;Orthografisch</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="110" />
        <source>Front View</source>
        <translation>Vorderansicht</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="111" />
        <source>Side View</source>
        <translation>Seitenansicht</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="112" />
        <source>Top View</source>
        <translation>Draufsicht</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="114" />
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="115" />
        <source>&amp;About Mien</source>
        <translation>Ü&amp;ber Mien</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="116" />
        <source>About Mien</source>
        <translation>Über Mien</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="117" />
        <source>Mien: facial rigging and expression retargeting.
Navigation: Alt+left or middle drag orbits, Alt+middle or Shift+middle pans, the wheel or Alt+right zooms, F frames.</source>
        <translation>Mien: Gesichts-Rigging und Übertragung von Ausdrücken.
Navigation: Alt+links oder mittlere Maustaste ziehen dreht, Alt+Mitte oder Umschalt+Mitte verschiebt, das Mausrad oder Alt+rechts zoomt, F passt ein.</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="127" />
        <source>%1 meshes, %2 vertices, %3 faces</source>
        <translation>%1 Netze, %2 Punkte, %3 Flächen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="128" />
        <source>Mien - %1</source>
        <translation>Mien - %1</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="129" />
        <source>Showing %1</source>
        <translation>Zeige %1</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="134" />
        <source>Another job is running</source>
        <translation>Ein anderer Auftrag läuft</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="159" />
        <source>Building sample</source>
        <translation>Beispiel wird erzeugt</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="160" />
        <source>sample head</source>
        <translation>Beispielkopf</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="167" />
        <source>Importing</source>
        <translation>Importiere</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="175" />
        <source>Nothing to export</source>
        <translation>Nichts zu exportieren</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="178" />
        <source>Export scene</source>
        <translation>Szene exportieren</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="179" />
        <source>Scene files</source>
        <translation>Szenendateien</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="183" />
        <source>Exporting</source>
        <translation>Exportiere</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="185" />
        <source>Exported %1</source>
        <translation>%1 exportiert</translation>
    </message>
</context>
<context>
    <name>mien::widgets::Viewport</name>
    <message>
        <location filename="../widgets/viewport/viewport.cpp" line="33" />
        <source>Orbit: Alt+left drag or middle drag. Pan: Alt+middle or Shift+middle drag. Zoom: wheel or Alt+right drag. F frames the scene.</source>
        <translation>Drehen: Alt+links oder Mitte ziehen. Verschieben: Alt+Mitte oder Umschalt+Mitte ziehen. Zoomen: Mausrad oder Alt+rechts ziehen. F passt die Szene ein.</translation>
    </message>
</context>
</TS>