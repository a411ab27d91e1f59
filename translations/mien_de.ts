<?xml version='1.0' encoding='utf-8'?>
<TS version="2.1" language="de_DE">
<context>
    <name>main</name>
    <message>
        <location filename="../app/gui/main.cpp" line="43" />
        <source>Facial rigging and expression retargeting workstation</source>
        <translation>Arbeitsplatz für Gesichts-Rigging und die Übertragung von Ausdrücken</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="46" />
        <source>Mesh or scene file to open</source>
        <translation>Zu öffnende Netz- oder Szenendatei</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="47" />
        <source>Open the built-in sample head</source>
        <translation>Den eingebauten Beispielkopf öffnen</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="49" />
        <source>Save a picture of the window once the scene is shown, then quit</source>
        <translation>Ein Bild des Fensters speichern, sobald die Szene gezeigt ist, dann beenden</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="51" />
        <source>Start with the wireframe overlay</source>
        <translation>Mit dem Drahtgitter beginnen</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="53" />
        <source>Start with the Place Landmarks tool</source>
        <translation>Mit dem Werkzeug Landmarken setzen beginnen</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="56" />
        <source>Draw N orbiting frames at rest and N while navigating, print both mean frame times, then quit</source>
        <translation>N kreisende Bilder in Ruhe und N beim Navigieren zeichnen, beide mittleren Bildzeiten ausgeben, dann beenden</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="59" />
        <source>Mesh, scene or project file to open</source>
        <translation>Zu öffnende Netz-, Szenen- oder Projektdatei</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="61" />
        <source>Window size, e.g. 1600x1000</source>
        <translation>Fenstergröße, z. B. 1600x1000</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="81" />
        <source>Mien</source>
        <translation>Mien</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="82" />
        <source>Mien did not close cleanly last time. Restore the unsaved work?</source>
        <translation>Mien wurde zuletzt nicht sauber beendet. Die ungesicherte Arbeit wiederherstellen?</translation>
    </message>
</context>
<context>
    <name>mien::widgets::BrushSelectTool</name>
    <message>
        <location filename="../widgets/viewport/selection_tools.cpp" line="59" />
        <location filename="../widgets/viewport/selection_tools.cpp" line="152" />
        <source>Brush select</source>
        <translation>Pinselauswahl</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/selection_tools.cpp" line="62" />
        <source>Drag to paint vertices into the selection, Ctrl+drag erases; [ and ] resize the brush (%1 px)</source>
        <translation>Ziehen malt Punkte in die Auswahl, Strg+Ziehen radiert; [ und ] ändern die Pinselgröße (%1 px)</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/selection_tools.cpp" line="152" />
        <source>Brush deselect</source>
        <translation>Pinsel abwählen</translation>
    </message>
</context>
<context>
    <name>mien::widgets::ExportDialog</name>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="119" />
        <source>Export %1</source>
        <translation>%1 exportieren</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="124" />
        <source>Mesh</source>
        <translation>Netz</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="126" />
        <source>Normals</source>
        <translation>Normalen</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="127" />
        <source>Write vertex normals (smooth ones are computed when the mesh has none)</source>
        <translation>Punktnormalen schreiben (glatte werden berechnet, wenn das Netz keine hat)</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="128" />
        <source>UVs</source>
        <translation>UVs</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="129" />
        <source>Write texture coordinates when the mesh has them</source>
        <translation>Texturkoordinaten schreiben, wenn das Netz welche hat</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="130" />
        <source>Source vertex ids (glTF)</source>
        <translation>Quellpunkt-Nummern (glTF)</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="131" />
        <source>The _MIEN_VERTEX attribute: lets Mien weld the file's UV seams back to the original vertices</source>
        <translation>Das Attribut _MIEN_VERTEX: damit verschweißt Mien die UV-Nähte der Datei wieder zu den ursprünglichen Punkten</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="140" />
        <source>Write</source>
        <translation>Schreiben</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="143" />
        <source>The file is read back after writing and the result is reported.</source>
        <translation>Die Datei wird nach dem Schreiben zurückgelesen und das Ergebnis gemeldet.</translation>
    </message>
</context>
<context>
    <name>mien::widgets::ImportDialog</name>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="22" />
        <source>Centimetres</source>
        <translation>Zentimeter</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="23" />
        <source>Metres</source>
        <translation>Meter</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="24" />
        <source>Millimetres</source>
        <translation>Millimeter</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="25" />
        <source>Inches</source>
        <translation>Zoll</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="26" />
        <source>Custom</source>
        <translation>Eigener Wert</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="38" />
        <source>Every coordinate is multiplied by this on writing</source>
        <translation>Jede Koordinate wird beim Schreiben damit multipliziert</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="39" />
        <source>Every coordinate is multiplied by this on reading</source>
        <translation>Jede Koordinate wird beim Lesen damit multipliziert</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="46" />
        <source>Y up (Maya, Unity, glTF)</source>
        <translation>Y oben (Maya, Unity, glTF)</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="47" />
        <source>Z up (Blender, 3ds Max, Unreal)</source>
        <translation>Z oben (Blender, 3ds Max, Unreal)</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="48" />
        <source>The up axis the file gets</source>
        <translation>Die Hochachse, die die Datei bekommt</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="48" />
        <source>The up axis the file was made with</source>
        <translation>Die Hochachse, mit der die Datei erstellt wurde</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="55" />
        <source>Write in</source>
        <translation>Schreiben in</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="55" />
        <source>File units</source>
        <translation>Einheiten der Datei</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="56" />
        <source>Scale</source>
        <translation>Maßstab</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="57" />
        <source>Up axis</source>
        <translation>Hochachse</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="78" />
        <source>Template</source>
        <translation>Vorlage</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="79" />
        <source>Target</source>
        <translation>Ziel</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="84" />
        <source>Import %1</source>
        <translation>%1 importieren</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="89" />
        <source>Template: the face with the expressions to copy. Target: the new character head.</source>
        <translation>Vorlage: das Gesicht mit den zu kopierenden Ausdrücken. Ziel: der neue Charakterkopf.</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="90" />
        <source>Import as</source>
        <translation>Importieren als</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="92" />
        <source>Embed in the project file</source>
        <translation>In die Projektdatei einbetten</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="93" />
        <source>Store the mesh inside the .mien file instead of a reference to this file</source>
        <translation>Das Netz in der .mien-Datei speichern statt eines Verweises auf diese Datei</translation>
    </message>
</context>
<context>
    <name>mien::widgets::LandmarkDock</name>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="59" />
        <source>Landmarks</source>
        <translation>Landmarken</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="66" />
        <source>Landmark</source>
        <translation>Landmarke</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="69" />
        <source>The active landmark is placed by the next click in a view (Place Landmarks tool, L)</source>
        <translation>Die aktive Landmarke wird mit dem nächsten Klick in eine Ansicht gesetzt (Werkzeug Landmarken setzen, L)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="78" />
        <source>Mirror</source>
        <translation>Spiegeln</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="78" />
        <source>Place missing landmarks of the active view from their mirror partners</source>
        <translation>Fehlende Landmarken der aktiven Ansicht von ihren Spiegelpartnern setzen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="80" />
        <source>Suggest</source>
        <translation>Vorschlagen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="80" />
        <source>Place the active view's missing landmarks from the other mesh, by the alignment of the pairs placed</source>
        <translation>Die fehlenden Landmarken der aktiven Ansicht vom anderen Netz übernehmen, ausgerichtet an den gesetzten Paaren</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="81" />
        <source>Remove</source>
        <translation>Entfernen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="81" />
        <source>Remove the active landmark from the active view</source>
        <translation>Die aktive Landmarke aus der aktiven Ansicht entfernen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="84" />
        <source>Import...</source>
        <translation>Importieren...</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="85" />
        <source>Read a landmark file (JSON) for the active view's mesh</source>
        <translation>Eine Landmarkendatei (JSON) für das Netz der aktiven Ansicht lesen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="86" />
        <source>Export...</source>
        <translation>Exportieren...</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="87" />
        <source>Write the active view's landmarks as JSON</source>
        <translation>Die Landmarken der aktiven Ansicht als JSON schreiben</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/docks/landmark_dock.cpp" line="106" />
        <source>%n landmark(s) placed from the mirror side</source>
        <translation><numerusform>%n Landmarke von der Spiegelseite gesetzt</numerusform><numerusform>%n Landmarken von der Spiegelseite gesetzt</numerusform></translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/docks/landmark_dock.cpp" line="110" />
        <source>%n landmark(s) suggested from the alignment</source>
        <translation><numerusform>%n Landmarke aus der Ausrichtung vorgeschlagen</numerusform><numerusform>%n Landmarken aus der Ausrichtung vorgeschlagen</numerusform></translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="111" />
        <source>Place at least three landmarks on both meshes first</source>
        <translation>Zuerst mindestens drei Landmarken auf beiden Netzen setzen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="121" />
        <source>Remove %1</source>
        <translation>%1 entfernen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="124" />
        <source>Import landmarks</source>
        <translation>Landmarken importieren</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="124" />
        <location filename="../widgets/docks/landmark_dock.cpp" line="132" />
        <source>Landmark files (*.json)</source>
        <translation>Landmarkendateien (*.json)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="127" />
        <location filename="../widgets/docks/landmark_dock.cpp" line="135" />
        <source>Mien</source>
        <translation>Mien</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="130" />
        <source>Export landmarks</source>
        <translation>Landmarken exportieren</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="171" />
        <source>position</source>
        <translation>Position</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="172" />
        <source>Placed (vertex %1)</source>
        <translation>Gesetzt (Punkt %1)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="172" />
        <source>Not placed</source>
        <translation>Nicht gesetzt</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="182" />
        <source>Template: %1 placed, target: %2 placed</source>
        <translation>Vorlage: %1 gesetzt, Ziel: %2 gesetzt</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="224" />
        <source>Every landmark is placed on the %1</source>
        <translation>Alle Landmarken sind gesetzt (%1)</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/docks/landmark_dock.cpp" line="239" />
        <source>Mirror %n landmark(s)</source>
        <translation><numerusform>%n Landmarke spiegeln</numerusform><numerusform>%n Landmarken spiegeln</numerusform></translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/docks/landmark_dock.cpp" line="258" />
        <source>Suggest %n landmark(s)</source>
        <translation><numerusform>%n Landmarke vorschlagen</numerusform><numerusform>%n Landmarken vorschlagen</numerusform></translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="269" />
        <source>Import landmarks for the %1</source>
        <translation>Landmarken importieren (%1)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="278" />
        <source>The %1 has no landmarks to export</source>
        <translation>Keine Landmarken zu exportieren (%1)</translation>
    </message>
</context>
<context>
    <name>mien::widgets::LandmarkTool</name>
    <message>
        <location filename="../widgets/viewport/landmark_tool.cpp" line="15" />
        <source>Place landmarks</source>
        <translation>Landmarken setzen</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/landmark_tool.cpp" line="18" />
        <source>Choose a landmark in the Landmarks panel, then click the surface</source>
        <translation>Eine Landmarke im Bedienfeld Landmarken wählen, dann auf die Oberfläche klicken</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/landmark_tool.cpp" line="19" />
        <source>Click to place %1; drag a marker to move it</source>
        <translation>Klicken setzt %1; eine Markierung ziehen verschiebt sie</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/landmark_tool.cpp" line="43" />
        <source>Place %1 on the %2</source>
        <translation>%1 setzen (%2)</translation>
    </message>
</context>
<context>
    <name>mien::widgets::MainWindow</name>
    <message>
        <location filename="../widgets/main_window.cpp" line="92" />
        <location filename="../widgets/main_window.cpp" line="483" />
        <source>Mien</source>
        <translation>Mien</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="78" />
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="79" />
        <source>Stop the running job; the project stays as it was</source>
        <translation>Laufenden Auftrag anhalten; das Projekt bleibt unverändert</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="92" />
        <location filename="../widgets/main_window.cpp" line="352" />
        <source>Cancelled</source>
        <translation>Abgebrochen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="127" />
        <source>Undo History</source>
        <translation>Verlauf</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="130" />
        <source>&lt;start&gt;</source>
        <translation>&lt;Anfang&gt;</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="131" />
        <source>Every change to the project; click a step to go back to it</source>
        <translation>Jede Änderung am Projekt; ein Klick auf einen Schritt kehrt zu ihm zurück</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="139" />
        <source>Main</source>
        <translation>Haupt</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="143" />
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="144" />
        <source>&amp;Open...</source>
        <translation>Ö&amp;ffnen...</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="148" />
        <source>Open mesh, scene or project</source>
        <translation>Netz, Szene oder Projekt öffnen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="149" />
        <source>Meshes, scenes and projects</source>
        <translation>Netze, Szenen und Projekte</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="153" />
        <source>Open a head mesh or scene (OBJ, glTF, FBX, DAE, PLY, STL, OFF) or a Mien project</source>
        <translation>Ein Kopfnetz oder eine Szene (OBJ, glTF, FBX, DAE, PLY, STL, OFF) oder ein Mien-Projekt öffnen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="154" />
        <source>&amp;Import...</source>
        <translation>&amp;Importieren...</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="155" />
        <source>Ctrl+I</source>
        <translation>Ctrl+I</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="156" />
        <source>Add a mesh to the project as the template or the target, with its units and up axis</source>
        <translation>Ein Netz als Vorlage oder Ziel zum Projekt hinzufügen, mit seinen Einheiten und seiner Hochachse</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="157" />
        <source>Open &amp;Recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="159" />
        <source>Open &amp;Sample Head</source>
        <translation>&amp;Beispielkopf öffnen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="162" />
        <source>Show the built-in procedural sample head</source>
        <translation>Den eingebauten prozeduralen Beispielkopf zeigen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="163" />
        <source>&amp;Save Project</source>
        <translation>Projekt &amp;speichern</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="165" />
        <source>Save the project (.mien): meshes by reference, landmarks and options</source>
        <translation>Das Projekt speichern (.mien): Netze als Verweis, Landmarken und Einstellungen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="166" />
        <source>Save Project &amp;As...</source>
        <translation>Projekt speichern &amp;unter...</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="168" />
        <location filename="../widgets/main_window.cpp" line="439" />
        <source>Save project</source>
        <translation>Projekt speichern</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="168" />
        <location filename="../widgets/main_window.cpp" line="439" />
        <source>Mien projects (*.mien)</source>
        <translation>Mien-Projekte (*.mien)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="172" />
        <source>&amp;Export...</source>
        <translation>&amp;Exportieren...</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="173" />
        <source>Ctrl+E</source>
        <translation>Ctrl+E</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="174" />
        <source>Write the scene as glTF/GLB, FBX, OBJ, PLY, STL or DAE</source>
        <translation>Die Szene als glTF/GLB, FBX, OBJ, PLY, STL oder DAE schreiben</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="176" />
        <source>&amp;Preferences...</source>
        <translation>&amp;Einstellungen...</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="179" />
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="182" />
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="183" />
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="185" />
        <source>&amp;Redo</source>
        <translation>&amp;Wiederholen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="190" />
        <source>Clear &amp;Selection</source>
        <translation>Auswahl &amp;aufheben</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="193" />
        <source>Clear selection</source>
        <translation>Auswahl aufheben</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="197" />
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="38" />
        <source>Frame &amp;All</source>
        <translation>&amp;Alles einpassen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="39" />
        <source>&amp;Wireframe on Shaded</source>
        <translation>&amp;Drahtgitter über Schattierung</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="41" />
        <source>&amp;Orthographic</source>
        <translation>&amp;Orthografisch</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="42" />
        <source>&amp;X-Ray</source>
        <translation>&amp;Röntgenansicht</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="43" />
        <source>See through surfaces to what lies behind them</source>
        <translation>Durch Oberflächen auf das Dahinterliegende sehen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="44" />
        <source>&amp;Normals</source>
        <translation>&amp;Normalen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="45" />
        <source>&amp;Colour By</source>
        <translation>&amp;Einfärben nach</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="46" />
        <source>Colour the surface by a per-vertex quantity, with a legend</source>
        <translation>Die Oberfläche nach einer Größe je Punkt einfärben, mit Legende</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="50" />
        <source>Front View</source>
        <translation>Vorderansicht</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="51" />
        <source>Side View</source>
        <translation>Seitenansicht</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="52" />
        <source>Top View</source>
        <translation>Draufsicht</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="54" />
        <source>&amp;Split View</source>
        <translation>&amp;Geteilte Ansicht</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="56" />
        <source>Ctrl+T</source>
        <translation>Ctrl+T</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="57" />
        <source>Template and target side by side</source>
        <translation>Vorlage und Ziel nebeneinander</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="59" />
        <source>&amp;Link Cameras</source>
        <translation>Kameras &amp;koppeln</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="62" />
        <source>Ctrl+L</source>
        <translation>Ctrl+L</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="63" />
        <source>Navigating one view moves the other the same way</source>
        <translation>Die Navigation in einer Ansicht bewegt die andere genauso</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="66" />
        <source>&amp;Panels</source>
        <translation>&amp;Bedienfelder</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="69" />
        <source>&amp;Reset Layout</source>
        <translation>Anordnung &amp;zurücksetzen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="79" />
        <source>&amp;Tools</source>
        <translation>&amp;Werkzeuge</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="83" />
        <source>Select &amp;Vertices</source>
        <translation>&amp;Punkte auswählen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="83" />
        <source>Select F&amp;aces</source>
        <translation>&amp;Flächen auswählen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="83" />
        <source>&amp;Brush Select</source>
        <translation>&amp;Pinselauswahl</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="83" />
        <source>Place &amp;Landmarks</source>
        <translation>&amp;Landmarken setzen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="201" />
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="202" />
        <source>&amp;About Mien</source>
        <translation>Ü&amp;ber Mien</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="203" />
        <source>About Mien</source>
        <translation>Über Mien</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="204" />
        <source>Mien: facial rigging and expression retargeting.
Navigation: Alt+left or middle drag orbits, Alt+middle or Shift+middle pans, the wheel or Alt+right zooms, F frames.</source>
        <translation>Mien: Gesichts-Rigging und Übertragung von Ausdrücken.
Navigation: Alt+links oder mittlere Maustaste ziehen dreht, Alt+Mitte oder Umschalt+Mitte verschiebt, das Mausrad oder Alt+rechts zoomt, F passt ein.</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="244" />
        <source>Nothing</source>
        <translation>Nichts</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="250" />
        <source>Blend Shape %1</source>
        <translation>Blendshape %1</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="254" />
        <source>%1: offset</source>
        <translation>%1: Versatz</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="282" />
        <source>%1 meshes, %2 vertices, %3 faces</source>
        <translation>%1 Netze, %2 Punkte, %3 Flächen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="286" />
        <source> | target: %1 vertices, %2 faces</source>
        <translation> | Ziel: %1 Punkte, %2 Flächen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="301" />
        <source>Nothing selected</source>
        <translation>Nichts ausgewählt</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="303" />
        <source>Face %1 selected</source>
        <translation>Fläche %1 ausgewählt</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="304" />
        <source>%1 faces selected</source>
        <translation>%1 Flächen ausgewählt</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="306" />
        <source>Vertex %1 selected</source>
        <translation>Punkt %1 ausgewählt</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="308" />
        <source>%1 vertices selected</source>
        <translation>%1 Punkte ausgewählt</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="329" />
        <source>Untitled</source>
        <translation>Unbenannt</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="330" />
        <source>%1%2 - Mien</source>
        <translation>%1%2 - Mien</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="408" />
        <source>Import %1 as %2</source>
        <translation>%1 als %2 importieren</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="416" />
        <source>Import mesh or scene</source>
        <translation>Netz oder Szene importieren</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="417" />
        <source>Meshes and scenes</source>
        <translation>Netze und Szenen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="464" />
        <source>Nothing to export: the project has no %1</source>
        <translation>Nichts zu exportieren: das Projekt hat kein %1</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="476" />
        <source>Exported %1 (%2)</source>
        <translation>%1 exportiert (%2)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="483" />
        <source>The project has unsaved changes. Discard them?</source>
        <translation>Das Projekt hat ungesicherte Änderungen. Verwerfen?</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="504" />
        <source>Restoring</source>
        <translation>Stelle wieder her</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="506" />
        <source>Restored the unsaved work</source>
        <translation>Ungesicherte Arbeit wiederhergestellt</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="509" />
        <source>Restore unsaved work</source>
        <translation>Ungesicherte Arbeit wiederherstellen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="510" />
        <source>restored work</source>
        <translation>wiederhergestellte Arbeit</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="335" />
        <source>Another job is running</source>
        <translation>Ein anderer Auftrag läuft</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="36" />
        <source>&amp;Frame Selected</source>
        <translation>Auswahl &amp;einpassen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="37" />
        <source>Frame the selection, or everything when nothing is selected</source>
        <translation>Die Auswahl einpassen, oder alles, wenn nichts ausgewählt ist</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="360" />
        <source>Building sample</source>
        <translation>Beispiel wird erzeugt</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="375" />
        <source>Showing the sample head</source>
        <translation>Zeige den Beispielkopf</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="377" />
        <source>sample head</source>
        <translation>Beispielkopf</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="386" />
        <source>Opening project</source>
        <translation>Öffne Projekt</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="388" />
        <location filename="../widgets/main_window.cpp" line="404" />
        <source>Opened %1</source>
        <translation>%1 geöffnet</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="402" />
        <source>Importing</source>
        <translation>Importiere</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="426" />
        <source>Saving</source>
        <translation>Speichere</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="428" />
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="451" />
        <source>Nothing to export</source>
        <translation>Nichts zu exportieren</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="454" />
        <source>Export scene</source>
        <translation>Szene exportieren</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="455" />
        <source>Scene files</source>
        <translation>Szenendateien</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="471" />
        <source>Exporting</source>
        <translation>Exportiere</translation>
    </message>
</context>
<context>
    <name>mien::widgets::PreferencesDialog</name>
    <message>
        <location filename="../widgets/dialogs/preferences_dialog.cpp" line="20" />
        <source>Preferences</source>
        <translation>Einstellungen</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/preferences_dialog.cpp" line="23" />
        <source>System default</source>
        <translation>Systemvorgabe</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/preferences_dialog.cpp" line="30" />
        <source>The language of menus and panels; takes effect when Mien starts next</source>
        <translation>Die Sprache der Menüs und Bedienfelder; gilt ab dem nächsten Start von Mien</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/preferences_dialog.cpp" line="31" />
        <source>Language</source>
        <translation>Sprache</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/preferences_dialog.cpp" line="34" />
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/preferences_dialog.cpp" line="36" />
        <source>How often unsaved work is written to the recovery file</source>
        <translation>Wie oft ungesicherte Arbeit in die Wiederherstellungsdatei geschrieben wird</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/preferences_dialog.cpp" line="37" />
        <source>Autosave every</source>
        <translation>Automatisch sichern alle</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/preferences_dialog.cpp" line="38" />
        <source>A new language applies from the next start.</source>
        <translation>Eine neue Sprache gilt ab dem nächsten Start.</translation>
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
    <name>mien::widgets::SelectTool</name>
    <message>
        <location filename="../widgets/viewport/selection_tools.cpp" line="25" />
        <source>Select vertices</source>
        <translation>Punkte auswählen</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/selection_tools.cpp" line="25" />
        <source>Select faces</source>
        <translation>Flächen auswählen</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/selection_tools.cpp" line="28" />
        <source>Click to select; Shift+click adds, Ctrl+click removes, a click on empty space clears</source>
        <translation>Klicken wählt aus; Umschalt+Klick fügt hinzu, Strg+Klick entfernt, ein Klick ins Leere hebt die Auswahl auf</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/selection_tools.cpp" line="39" />
        <source>Clear selection</source>
        <translation>Auswahl aufheben</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/selection_tools.cpp" line="52" />
        <source>Deselect vertex %1</source>
        <translation>Punkt %1 abwählen</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/selection_tools.cpp" line="52" />
        <source>Select vertex %1</source>
        <translation>Punkt %1 auswählen</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/selection_tools.cpp" line="53" />
        <source>Deselect face %1</source>
        <translation>Fläche %1 abwählen</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/selection_tools.cpp" line="53" />
        <source>Select face %1</source>
        <translation>Fläche %1 auswählen</translation>
    </message>
</context>
<context>
    <name>mien::widgets::SplitView</name>
    <message>
        <location filename="../widgets/viewport/split_view.cpp" line="49" />
        <source>Template</source>
        <translation>Vorlage</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/split_view.cpp" line="50" />
        <source>Target</source>
        <translation>Ziel</translation>
    </message>
</context>
<context>
    <name>mien::widgets::Viewport</name>
    <message>
        <location filename="../widgets/viewport/viewport.cpp" line="44" />
        <source>Orbit: Alt+left drag or middle drag. Pan: Alt+middle or Shift+middle drag. Zoom: wheel or Alt+right drag. F frames the scene.</source>
        <translation>Drehen: Alt+links oder Mitte ziehen. Verschieben: Alt+Mitte oder Umschalt+Mitte ziehen. Zoomen: Mausrad oder Alt+rechts ziehen. F passt die Szene ein.</translation>
    </message>
</context>
</TS>