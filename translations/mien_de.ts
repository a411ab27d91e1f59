<?xml version='1.0' encoding='utf-8'?>
<TS version="2.1" language="de_DE">
<context>
    <name>main</name>
    <message>
        <location filename="../app/gui/main.cpp" line="37" />
        <source>Facial rigging and expression retargeting workstation</source>
        <translation>Arbeitsplatz für Gesichts-Rigging und die Übertragung von Ausdrücken</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="40" />
        <source>Mesh or scene file to open</source>
        <translation>Zu öffnende Netz- oder Szenendatei</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="41" />
        <source>Open the built-in sample head</source>
        <translation>Den eingebauten Beispielkopf öffnen</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="43" />
        <source>Save a picture of the window once the scene is shown, then quit</source>
        <translation>Ein Bild des Fensters speichern, sobald die Szene gezeigt ist, dann beenden</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="45" />
        <source>Start with the wireframe overlay</source>
        <translation>Mit dem Drahtgitter beginnen</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="48" />
        <source>Draw N orbiting frames at rest and N while navigating, print both mean frame times, then quit</source>
        <translation>N kreisende Bilder in Ruhe und N beim Navigieren zeichnen, beide mittleren Bildzeiten ausgeben, dann beenden</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="51" />
        <source>Mesh, scene or project file to open</source>
        <translation>Zu öffnende Netz-, Szenen- oder Projektdatei</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="53" />
        <source>Window size, e.g. 1600x1000</source>
        <translation>Fenstergröße, z. B. 1600x1000</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="72" />
        <source>Mien</source>
        <translation>Mien</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="73" />
        <source>Mien did not close cleanly last time. Restore the unsaved work?</source>
        <translation>Mien wurde zuletzt nicht sauber beendet. Die ungesicherte Arbeit wiederherstellen?</translation>
    </message>
</context>
<context>
    <name>mien::widgets::MainWindow</name>
    <message>
        <location filename="../widgets/main_window.cpp" line="78" />
        <location filename="../widgets/main_window.cpp" line="419" />
        <source>Mien</source>
        <translation>Mien</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="64" />
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="65" />
        <source>Stop the running job; the project stays as it was</source>
        <translation>Laufenden Auftrag anhalten; das Projekt bleibt unverändert</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="78" />
        <location filename="../widgets/main_window.cpp" line="329" />
        <source>Cancelled</source>
        <translation>Abgebrochen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="98" />
        <source>Select vertex %1</source>
        <translation>Punkt %1 auswählen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="122" />
        <source>Undo History</source>
        <translation>Verlauf</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="125" />
        <source>&lt;start&gt;</source>
        <translation>&lt;Anfang&gt;</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="126" />
        <source>Every change to the project; click a step to go back to it</source>
        <translation>Jede Änderung am Projekt; ein Klick auf einen Schritt kehrt zu ihm zurück</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="132" />
        <source>Main</source>
        <translation>Haupt</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="136" />
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="137" />
        <source>&amp;Open...</source>
        <translation>Ö&amp;ffnen...</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="141" />
        <source>Open mesh, scene or project</source>
        <translation>Netz, Szene oder Projekt öffnen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="142" />
        <source>Meshes, scenes and projects</source>
        <translation>Netze, Szenen und Projekte</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="146" />
        <source>Open a head mesh or scene (OBJ, glTF, FBX, DAE, PLY, STL, OFF) or a Mien project</source>
        <translation>Ein Kopfnetz oder eine Szene (OBJ, glTF, FBX, DAE, PLY, STL, OFF) oder ein Mien-Projekt öffnen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="147" />
        <source>Open &amp;Recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="149" />
        <source>Open &amp;Sample Head</source>
        <translation>&amp;Beispielkopf öffnen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="152" />
        <source>Show the built-in procedural sample head</source>
        <translation>Den eingebauten prozeduralen Beispielkopf zeigen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="153" />
        <source>&amp;Save Project</source>
        <translation>Projekt &amp;speichern</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="155" />
        <source>Save the project (.mien): meshes by reference, landmarks and options</source>
        <translation>Das Projekt speichern (.mien): Netze als Verweis, Landmarken und Einstellungen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="156" />
        <source>Save Project &amp;As...</source>
        <translation>Projekt speichern &amp;unter...</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="158" />
        <location filename="../widgets/main_window.cpp" line="390" />
        <source>Save project</source>
        <translation>Projekt speichern</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="158" />
        <location filename="../widgets/main_window.cpp" line="390" />
        <source>Mien projects (*.mien)</source>
        <translation>Mien-Projekte (*.mien)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="162" />
        <source>&amp;Export...</source>
        <translation>&amp;Exportieren...</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="163" />
        <source>Ctrl+E</source>
        <translation>Ctrl+E</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="164" />
        <source>Write the scene as glTF/GLB, FBX, OBJ, PLY, STL or DAE</source>
        <translation>Die Szene als glTF/GLB, FBX, OBJ, PLY, STL oder DAE schreiben</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="166" />
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="169" />
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="170" />
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="172" />
        <source>&amp;Redo</source>
        <translation>&amp;Wiederholen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="177" />
        <source>Clear &amp;Selection</source>
        <translation>Auswahl &amp;aufheben</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="180" />
        <source>Clear selection</source>
        <translation>Auswahl aufheben</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="184" />
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="188" />
        <source>&amp;Wireframe on Shaded</source>
        <translation>&amp;Drahtgitter über Schattierung</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="192" />
        <source>&amp;Orthographic</source>
        <translation>&amp;Orthografisch</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="196" />
        <source>&amp;X-Ray</source>
        <translation>&amp;Röntgenansicht</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="199" />
        <source>See through surfaces to what lies behind them</source>
        <translation>Durch Oberflächen auf das Dahinterliegende sehen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="201" />
        <source>&amp;Normals</source>
        <translation>&amp;Normalen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="205" />
        <source>&amp;Colour By</source>
        <translation>&amp;Einfärben nach</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="206" />
        <source>Colour the surface by a per-vertex quantity, with a legend</source>
        <translation>Die Oberfläche nach einer Größe je Punkt einfärben, mit Legende</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="210" />
        <source>Front View</source>
        <translation>Vorderansicht</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="211" />
        <source>Side View</source>
        <translation>Seitenansicht</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="212" />
        <source>Top View</source>
        <translation>Draufsicht</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="214" />
        <source>&amp;Panels</source>
        <translation>&amp;Bedienfelder</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="216" />
        <source>&amp;Reset Layout</source>
        <translation>Anordnung &amp;zurücksetzen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="218" />
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="219" />
        <source>&amp;About Mien</source>
        <translation>Ü&amp;ber Mien</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="220" />
        <source>About Mien</source>
        <translation>Über Mien</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="221" />
        <source>Mien: facial rigging and expression retargeting.
Navigation: Alt+left or middle drag orbits, Alt+middle or Shift+middle pans, the wheel or Alt+right zooms, F frames.</source>
        <translation>Mien: Gesichts-Rigging und Übertragung von Ausdrücken.
Navigation: Alt+links oder mittlere Maustaste ziehen dreht, Alt+Mitte oder Umschalt+Mitte verschiebt, das Mausrad oder Alt+rechts zoomt, F passt ein.</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="262" />
        <source>Nothing</source>
        <translation>Nichts</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="268" />
        <source>Blend Shape %1</source>
        <translation>Blendshape %1</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="272" />
        <source>%1: offset</source>
        <translation>%1: Versatz</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="289" />
        <source>%1 meshes, %2 vertices, %3 faces</source>
        <translation>%1 Netze, %2 Punkte, %3 Flächen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="297" />
        <source>Nothing selected</source>
        <translation>Nichts ausgewählt</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="299" />
        <source>Vertex %1 selected</source>
        <translation>Punkt %1 ausgewählt</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="301" />
        <source>%1 vertices selected</source>
        <translation>%1 Punkte ausgewählt</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="306" />
        <source>Untitled</source>
        <translation>Unbenannt</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="307" />
        <source>%1%2 - Mien</source>
        <translation>%1%2 - Mien</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="413" />
        <source>Exported %1 (%2)</source>
        <translation>%1 exportiert (%2)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="419" />
        <source>The project has unsaved changes. Discard them?</source>
        <translation>Das Projekt hat ungesicherte Änderungen. Verwerfen?</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="440" />
        <source>Restoring</source>
        <translation>Stelle wieder her</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="442" />
        <source>Restored the unsaved work</source>
        <translation>Ungesicherte Arbeit wiederhergestellt</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="445" />
        <source>Restore unsaved work</source>
        <translation>Ungesicherte Arbeit wiederherstellen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="446" />
        <source>restored work</source>
        <translation>wiederhergestellte Arbeit</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="312" />
        <source>Another job is running</source>
        <translation>Ein anderer Auftrag läuft</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="185" />
        <source>&amp;Frame Selected</source>
        <translation>Auswahl &amp;einpassen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="186" />
        <source>Frame the selection, or everything when nothing is selected</source>
        <translation>Die Auswahl einpassen, oder alles, wenn nichts ausgewählt ist</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="337" />
        <source>Building sample</source>
        <translation>Beispiel wird erzeugt</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="339" />
        <source>Showing the sample head</source>
        <translation>Zeige den Beispielkopf</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="343" />
        <source>sample head</source>
        <translation>Beispielkopf</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="352" />
        <source>Opening project</source>
        <translation>Öffne Projekt</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="354" />
        <location filename="../widgets/main_window.cpp" line="364" />
        <source>Opened %1</source>
        <translation>%1 geöffnet</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="362" />
        <source>Importing</source>
        <translation>Importiere</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="367" />
        <source>Open %1</source>
        <translation>%1 öffnen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="377" />
        <source>Saving</source>
        <translation>Speichere</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="379" />
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="400" />
        <source>Nothing to export</source>
        <translation>Nichts zu exportieren</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="403" />
        <source>Export scene</source>
        <translation>Szene exportieren</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="404" />
        <source>Scene files</source>
        <translation>Szenendateien</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="408" />
        <source>Exporting</source>
        <translation>Exportiere</translation>
    </message>
</context>
<context>
    <name>mien::widgets::SceneDock</name>
    <message>
        <location filename="../widgets/docks/scene_dock.cpp" line="11" />
        <source>Scene</source>
        <translation>Szene</translation>
    </message>
    <message>
        <location filename="../widgets/docks/scene_dock.cpp" line="15" />
        <source>Item</source>
        <translation>Element</translation>
    </message>
    <message>
        <location filename="../widgets/docks/scene_dock.cpp" line="15" />
        <source>Details</source>
        <translation>Details</translation>
    </message>
    <message>
        <location filename="../widgets/docks/scene_dock.cpp" line="17" />
        <source>Meshes of the project by role, with their parts, blend shapes, bones and animations</source>
        <translation>Die Netze des Projekts nach Rolle, mit ihren Teilen, Blendshapes, Knochen und Animationen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/scene_dock.cpp" line="28" />
        <source>embedded</source>
        <translation>eingebettet</translation>
    </message>
    <message>
        <location filename="../widgets/docks/scene_dock.cpp" line="32" />
        <source>%1 vertices, %2 faces</source>
        <translation>%1 Punkte, %2 Flächen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/scene_dock.cpp" line="34" />
        <source>Blend shapes</source>
        <translation>Blendshapes</translation>
    </message>
    <message>
        <location filename="../widgets/docks/scene_dock.cpp" line="39" />
        <source>Bones</source>
        <translation>Knochen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/scene_dock.cpp" line="44" />
        <source>Animation %1</source>
        <translation>Animation %1</translation>
    </message>
    <message>
        <location filename="../widgets/docks/scene_dock.cpp" line="44" />
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
</context>
<context>
    <name>mien::widgets::Viewport</name>
    <message>
        <location filename="../widgets/viewport/viewport.cpp" line="40" />
        <source>Orbit: Alt+left drag or middle drag. Pan: Alt+middle or Shift+middle drag. Zoom: wheel or Alt+right drag. F frames the scene.</source>
        <translation>Drehen: Alt+links oder Mitte ziehen. Verschieben: Alt+Mitte oder Umschalt+Mitte ziehen. Zoomen: Mausrad oder Alt+rechts ziehen. F passt die Szene ein.</translation>
    </message>
</context>
</TS>