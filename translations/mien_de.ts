<?xml version='1.0' encoding='utf-8'?>
<TS version="2.1" language="de_DE">
<context>
    <name>main</name>
    <message>
        <location filename="../app/gui/main.cpp" line="137" />
        <source>Facial rigging and expression retargeting workstation</source>
        <translation>Arbeitsplatz für Gesichts-Rigging und die Übertragung von Ausdrücken</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="140" />
        <source>Mesh or scene file to open</source>
        <translation>Zu öffnende Netz- oder Szenendatei</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="39" />
        <source>Open the built-in sample head</source>
        <translation>Den eingebauten Beispielkopf öffnen</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="41" />
        <source>Save a picture of the window once the scene is shown, then quit</source>
        <translation>Ein Bild des Fensters speichern, sobald die Szene gezeigt ist, dann beenden</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="45" />
        <source>With --screenshot: the 3D view's own picture, without the rest of the window</source>
        <translation>Mit --screenshot: nur das Bild der 3D-Ansicht, ohne den Rest des Fensters</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="47" />
        <source>Show the scene's first clip at this time, in seconds, paused</source>
        <translation>Den ersten Clip der Szene zu dieser Zeit zeigen, in Sekunden, angehalten</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="49" />
        <source>Start with the wireframe overlay</source>
        <translation>Mit dem Drahtgitter beginnen</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="52" />
        <source>Bring this panel to the front (landmarks, fit, transfer, bones, detail, tears, expressions)</source>
        <translation>Diesen Bereich nach vorn holen (landmarks, fit, transfer, bones, detail, tears, expressions)</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="57" />
        <source>Fit, transfer every expression and preview this one on the template and the result</source>
        <translation>Anpassen, alle Ausdrücke übertragen und diesen auf Vorlage und Ergebnis zeigen</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="60" />
        <source>Start with the Place Landmarks tool</source>
        <translation>Mit dem Werkzeug Landmarken setzen beginnen</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="62" />
        <source>Frame each view on its mesh's landmarks</source>
        <translation>Jede Ansicht auf die Landmarken ihres Netzes einpassen</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="65" />
        <source>Draw N orbiting frames at rest and N while navigating, print both mean frame times, then quit</source>
        <translation>N kreisende Bilder in Ruhe und N beim Navigieren zeichnen, beide mittleren Bildzeiten ausgeben, dann beenden</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="68" />
        <source>Mesh, scene or project file to open</source>
        <translation>Zu öffnende Netz-, Szenen- oder Projektdatei</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="70" />
        <source>Window size, e.g. 1600x1000</source>
        <translation>Fenstergröße, z. B. 1600x1000</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="72" />
        <source>Start from the front, side or top view</source>
        <translation>Mit der Vorder-, Seiten- oder Draufsicht beginnen</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="75" />
        <source>Rig the head automatically and show the rig</source>
        <translation>Den Kopf automatisch riggen und das Rig zeigen</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="77" />
        <source>With --auto-rig: select this joint and the Pose Bones tool</source>
        <translation>Mit --auto-rig: dieses Gelenk und das Werkzeug Knochen posieren wählen</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="80" />
        <source>Load detail regions (JSON) onto the head and show them</source>
        <translation>Detailbereiche (JSON) auf den Kopf laden und zeigen</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="83" />
        <source>With --detail: the time of the clip to show, in seconds</source>
        <translation>Mit --detail: der zu zeigende Zeitpunkt des Clips, in Sekunden</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="86" />
        <source>With --detail: show the first region's pattern layer gizmo</source>
        <translation>Mit --detail: das Ebenen-Gizmo der ersten Region zeigen</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="89" />
        <source>Add a shedding tear and a drop at the head's left eye and show them, framed</source>
        <translation>Eine laufende Träne und einen Tropfen am linken Auge des Kopfes hinzufügen und gerahmt zeigen</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="91" />
        <source>Load tears (JSON) onto the head and show them, framed</source>
        <translation>Tränen (JSON) auf den Kopf laden und gerahmt zeigen</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="94" />
        <source>With --tears: the time of the clip to show, in seconds</source>
        <translation>Mit --tears: der zu zeigende Zeitpunkt des Clips, in Sekunden</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="97" />
        <source>Show the Expressions panel with the head's shapes</source>
        <translation>Das Ausdrücke-Fenster mit den Formen des Kopfes zeigen</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="99" />
        <source>Drive the head's shapes with a captured take (CSV) and show it</source>
        <translation>Die Formen des Kopfes mit einer aufgenommenen Performance (CSV) antreiben und zeigen</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="102" />
        <source>With --take: the time of the take to show, in seconds</source>
        <translation>Mit --take: der zu zeigende Zeitpunkt der Aufnahme, in Sekunden</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="106" />
        <source>Save the project to this file once the scene is shown (rigged with --auto-rig), then quit</source>
        <translation>Das Projekt in diese Datei speichern, sobald die Szene gezeigt wird (mit --auto-rig geriggt), dann beenden</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="111" />
        <source>Export the template to this file once the scene is shown (and saved with --save-as), then quit</source>
        <translation>Die Vorlage in diese Datei exportieren, sobald die Szene gezeigt wird (und mit --save-as gespeichert ist), dann beenden</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="512" />
        <source>Mien</source>
        <translation>Mien</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="513" />
        <source>Mien did not close cleanly last time. Restore the unsaved work?</source>
        <translation>Mien wurde zuletzt nicht sauber beendet. Die ungesicherte Arbeit wiederherstellen?</translation>
    </message>
</context>
<context>
    <name>mien::widgets::BonesDock</name>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="86" />
        <source>Bones</source>
        <translation>Knochen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="135" />
        <source>Facial bones: k-means groups on the facial mask (seed §4.3.2); releasing the slider re-rigs</source>
        <translation>Gesichtsknochen: k-Means-Gruppen auf der Gesichtsmaske (Vorlage §4.3.2); Loslassen des Reglers riggt neu</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="140" />
        <source>Facial bones</source>
        <translation>Gesichtsknochen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="153" />
        <source>Depth groups of the head (seed: 3): the front one is the facial mask, the back one the back of the head</source>
        <translation>Tiefengruppen des Kopfes (Vorlage: 3): die vorderste ist die Gesichtsmaske, die hinterste der Hinterkopf</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="154" />
        <source>Head groups</source>
        <translation>Kopfgruppen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="155" />
        <source>How much denser the bones are around the eyes (1: like the rest of the face)</source>
        <translation>Wie viel dichter die Knochen um die Augen liegen (1: wie im übrigen Gesicht)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="156" />
        <source>How much denser the bones are around the mouth (1: like the rest of the face)</source>
        <translation>Wie viel dichter die Knochen um den Mund liegen (1: wie im übrigen Gesicht)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="157" />
        <source>Eye density</source>
        <translation>Dichte an den Augen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="158" />
        <source>Mouth density</source>
        <translation>Dichte am Mund</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="160" />
        <source>Smooth (bone heat)</source>
        <translation>Weich (Bone Heat)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="160" />
        <source>Rigid (seed)</source>
        <translation>Starr (Vorlage)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="162" />
        <source>Smooth: bone heat, at most 4 influences. Rigid: each vertex follows one bone, as the seed groups them</source>
        <translation>Weich: Bone Heat, höchstens 4 Einflüsse. Starr: jeder Punkt folgt einem Knochen, wie die Vorlage gruppiert</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="163" />
        <source>Weights</source>
        <translation>Gewichte</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="165" />
        <source>Linear blend</source>
        <translation>Linear</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="165" />
        <source>Dual quaternion</source>
        <translation>Duale Quaternionen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="166" />
        <source>How the preview deforms the mesh; dual quaternions keep volume under twist</source>
        <translation>Wie die Vorschau das Netz verformt; duale Quaternionen erhalten das Volumen bei Verdrehung</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="167" />
        <source>Skinning</source>
        <translation>Skinning</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="539" />
        <source>%1 facial bones (preview, %2 ms)</source>
        <translation>%1 Gesichtsknochen (Vorschau, %2 ms)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="99" />
        <source>Auto-Rig</source>
        <translation>Auto-Rig</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="101" />
        <source>Place head, neck, jaw, eye and facial bones on the mesh of the template view and weight it (Ctrl+Shift+R)</source>
        <translation>Kopf-, Hals-, Kiefer-, Augen- und Gesichtsknochen auf das Netz der Vorlagenansicht setzen und gewichten (Strg+Umschalt+R)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="102" />
        <source>Ctrl+Shift+R</source>
        <translation>Ctrl+Shift+R</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="104" />
        <source>Show the rig in the template view</source>
        <translation>Das Rig in der Vorlagenansicht zeigen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="110" />
        <source>Joint</source>
        <translation>Gelenk</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="110" />
        <source>Vertices</source>
        <translation>Punkte</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="112" />
        <source>The joint hierarchy; select a joint to see its weights and pose it</source>
        <translation>Die Gelenkhierarchie; ein Gelenk auswählen, um seine Gewichte zu sehen und es zu posieren</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="168" />
        <source>Fit bone poses to the blend shapes</source>
        <translation>Knochenposen an die Blendshapes anpassen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="170" />
        <source>Also fit a bone pose to each blend shape of the head (how much of each shape the bones reproduce) and play them in turn as the clip "shapes"; a head without blend shapes rigs without it</source>
        <translation>Zusätzlich an jede Blendshape des Kopfes eine Knochenpose anpassen (wie viel jeder Form die Knochen wiedergeben) und sie nacheinander als Clip „shapes“ abspielen; ein Kopf ohne Blendshapes wird ohne dies geriggt</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="178" />
        <source>Turn X</source>
        <translation>Drehen X</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="178" />
        <source>Turn Y</source>
        <translation>Drehen Y</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="178" />
        <source>Turn Z</source>
        <translation>Drehen Z</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="182" />
        <source>Turn the selected joint about the scene's axis, in degrees (preview only)</source>
        <translation>Das ausgewählte Gelenk um die Achse der Szene drehen, in Grad (nur Vorschau)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="193" />
        <source>Save Pose as Shape</source>
        <translation>Pose als Form speichern</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="195" />
        <source>Keep the pose of the turn sliders as a blend shape of the rig (for the Expressions panel and export)</source>
        <translation>Die Pose der Drehregler als Blendshape des Rigs behalten (für das Ausdrücke-Fenster und den Export)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="117" />
        <source>The rig's clips: chew (seed Fig. 4.11-4.12), blink (Fig. 4.13), head turn (Fig. 4.8)</source>
        <translation>Die Clips des Rigs: Kauen (Vorlage Abb. 4.11-4.12), Blinzeln (Abb. 4.13), Kopfdrehung (Abb. 4.8)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="118" />
        <source>Play Clip</source>
        <translation>Clip abspielen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="120" />
        <source>Play the clip in the timeline (it loops; the timeline scrubs it)</source>
        <translation>Den Clip in der Zeitleiste abspielen (in Schleife; die Zeitleiste spult ihn)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="538" />
        <source>%1 facial bones (preview, %2 ms): release the slider to rig</source>
        <translation>%1 Gesichtsknochen (Vorschau, %2 ms): Schieberegler loslassen, um zu riggen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="576" />
        <source>Select a joint and turn it first: the pose becomes the shape</source>
        <translation>Zuerst ein Gelenk wählen und drehen: die Pose wird die Form</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="583" />
        <source>The rig has no skinned mesh</source>
        <translation>Das Rig hat kein gebundenes Netz</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="597" />
        <source>Save pose as shape %1</source>
        <translation>Pose als Form %1 speichern</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="598" />
        <source>Saved the pose as the rig's shape %1</source>
        <translation>Pose als Form %1 des Rigs gespeichert</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="612" />
        <source>Rig clip %1</source>
        <translation>Rig-Clip %1</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="282" />
        <source>Open or import a head first</source>
        <translation>Zuerst einen Kopf öffnen oder importieren</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="301" />
        <source>Rigging</source>
        <translation>Riggen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="312" />
        <source>; bones fitted to %1 shapes, RMS error %2 % of the shape's motion on average, %3 % at most</source>
        <translation>; Knochen an %1 Formen angepasst, RMS-Fehler im Mittel %2 % der Bewegung der Form, höchstens %3 %</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="326" />
        <source>Rigged: %1 joints</source>
        <translation>Geriggt: %1 Gelenke</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="332" />
        <source>Auto-rig: %1 joints, %2 facial bones</source>
        <translation>Auto-Rig: %1 Gelenke, %2 Gesichtsknochen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="344" />
        <source>No rig yet: Auto-Rig places the bones on the mesh of the template view</source>
        <translation>Noch kein Rig: Auto-Rig setzt die Knochen auf das Netz der Vorlagenansicht</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="384" />
        <source>Rig: %1 joints (%2 facial), %3 clips</source>
        <translation>Rig: %1 Gelenke (%2 im Gesicht), %3 Clips</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="387" />
        <source>Note: %1</source>
        <translation>Hinweis: %1</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="417" />
        <source>weight of %1</source>
        <translation>Gewicht von %1</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="470" />
        <source>Cannot place %1 facial bones: the facial mask has %2 vertices</source>
        <translation>%1 Gesichtsknochen lassen sich nicht platzieren: die Gesichtsmaske hat %2 Vertices</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="513" />
        <source>Cannot place %1 facial bones: %2</source>
        <translation>%1 Gesichtsknochen lassen sich nicht platzieren: %2</translation>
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
    <name>mien::widgets::CorrespondenceDock</name>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="118" />
        <source>Closest point</source>
        <translation>Nächster Flächenpunkt</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="120" />
        <source>Thin-plate</source>
        <translation>Dünnplatten-Spline</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="120" />
        <source>Shepard</source>
        <translation>Shepard</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="121" />
        <source>How landmark motion spreads to the other vertices: the best affine motion plus the inverse-distance blend of the rest (default: keeps the lids' edges where they belong), a thin-plate spline, or the inverse-distance blend alone</source>
        <translation>Wie sich die Bewegung der Landmarken auf die übrigen Punkte verteilt: die beste affine Bewegung plus die Mischung des Rests nach inverser Entfernung (Standard: hält die Lidränder an ihrem Platz), ein Thin-Plate-Spline oder die Mischung nach inverser Entfernung allein</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="125" />
        <source>Eigen (fast)</source>
        <translation>Eigen (schnell)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="125" />
        <source>Ceres (barrier)</source>
        <translation>Ceres (Barriere)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="125" />
        <source>None</source>
        <translation>Keine</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="126" />
        <source>Remove fold-overs while keeping the template's shape; Ceres adds a barrier against inverted triangles</source>
        <translation>Überfaltungen entfernen und die Form der Vorlage bewahren; Ceres fügt eine Barriere gegen umgeklappte Dreiecke hinzu</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="127" />
        <source>Map</source>
        <translation>Abbildung</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="128" />
        <source>Field</source>
        <translation>Feld</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="129" />
        <source>Refine</source>
        <translation>Verfeinern</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="112" />
        <location filename="../widgets/docks/transfer_docks.cpp" line="131" />
        <location filename="../widgets/docks/transfer_docks.cpp" line="237" />
        <source>Fit</source>
        <translation>Anpassen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="118" />
        <source>Nearest vertex</source>
        <translation>Nächster Punkt</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="119" />
        <source>Closest point on the target surface, or the nearest target vertex (the seed's mapping)</source>
        <translation>Nächster Punkt der Zielfläche oder der nächste Zielpunkt (die Zuordnung der Dissertation)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="132" />
        <source>Fit the template to the target: align, displacement field, map, order check, refine (Ctrl+Shift+F)</source>
        <translation>Die Vorlage an das Ziel anpassen: ausrichten, Verschiebungsfeld, abbilden, Reihenfolge prüfen, verfeinern (Strg+Umschalt+F)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="133" />
        <source>Ctrl+Shift+F</source>
        <translation>Ctrl+Shift+F</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="138" />
        <source>Show the fitted template in the target view</source>
        <translation>Die angepasste Vorlage in der Zielansicht zeigen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="145" />
        <source>Colour the template by the fitted part</source>
        <translation>Die Vorlage nach dem angepassten Teil einfärben</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="147" />
        <source>1 where the template is fitted to the target, 0 where it follows (mouth and eye sockets, separate parts)</source>
        <translation>1, wo die Vorlage an das Ziel angepasst wird, 0, wo sie mitgeführt wird (Mund- und Augenhöhlen, getrennte Teile)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="150" />
        <source>Exclude Selection</source>
        <translation>Auswahl ausschließen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="151" />
        <source>Leave the vertices selected on the template (brush: B) out of the fit</source>
        <translation>Die auf der Vorlage ausgewählten Punkte (Pinsel: B) nicht anpassen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="152" />
        <source>Include Selection</source>
        <translation>Auswahl einschließen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="153" />
        <source>Fit the vertices selected on the template even where the automatic mask left them out</source>
        <translation>Die auf der Vorlage ausgewählten Punkte anpassen, auch wo die automatische Maske sie ausließ</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="154" />
        <source>Clear Edits</source>
        <translation>Änderungen verwerfen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="155" />
        <source>Back to the automatic mask</source>
        <translation>Zurück zur automatischen Maske</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="161" />
        <location filename="../widgets/docks/transfer_docks.cpp" line="164" />
        <source>Select template vertices first (brush select, B, in the template view)</source>
        <translation>Zuerst Punkte der Vorlage auswählen (Pinselauswahl, B, in der Vorlagenansicht)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="169" />
        <source>Fix by hand: tool C, drag in the target view</source>
        <translation>Von Hand korrigieren: Werkzeug C, in der Zielansicht ziehen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="171" />
        <source>Clear Pins</source>
        <translation>Nadeln entfernen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="172" />
        <source>Remove every manual fix and re-fit</source>
        <translation>Alle Korrekturen von Hand entfernen und neu anpassen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="180" />
        <source>Fold-overs left (click to frame):</source>
        <translation>Verbleibende Überfaltungen (Klick passt ein):</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="225" />
        <source>Exclude %1 vertices from the fit</source>
        <translation>%1 Punkte von der Anpassung ausschließen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="225" />
        <source>Include %1 vertices in the fit</source>
        <translation>%1 Punkte in die Anpassung einschließen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="234" />
        <source>Clear the fit mask edits</source>
        <translation>Änderungen der Anpassungsmaske verwerfen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="243" />
        <source>Pin vertex %1</source>
        <translation>Punkt %1 festheften</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="249" />
        <source>Remove the pin of vertex %1</source>
        <translation>Die Nadel von Punkt %1 entfernen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="254" />
        <source>Clear the pins</source>
        <translation>Die Nadeln entfernen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="262" />
        <source>Import a template and a target first</source>
        <translation>Zuerst eine Vorlage und ein Ziel importieren</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="289" />
        <source>Fitting</source>
        <translation>Passe an</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="316" />
        <source>Fitted: %1 fold-overs before the refine, %2 after</source>
        <translation>Angepasst: %1 Überfaltungen vor dem Verfeinern, %2 danach</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="335" />
        <source>Not fitted yet. Place landmarks on both meshes (at least four named alike), then Fit.</source>
        <translation>Noch nicht angepasst. Landmarken auf beiden Netzen setzen (mindestens vier gleichnamige), dann Anpassen.</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="413" />
        <source>Warning: the landmarks fit only mirrored (%1 % apart mirrored, %2 % as they are): one head is mirrored, or its left and right landmarks are swapped</source>
        <translation>Warnung: Die Landmarken passen nur gespiegelt (%1 % Abstand gespiegelt, %2 % so wie sie sind): Ein Kopf ist gespiegelt, oder seine linken und rechten Landmarken sind vertauscht</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="418" />
        <source>Warning: the landmarks are %1 % of the target's size apart after alignment: some are misplaced or name other points on the two heads</source>
        <translation>Warnung: Die Landmarken liegen nach der Ausrichtung %1 % der Zielgröße auseinander: Einige sind falsch gesetzt oder benennen auf den beiden Köpfen verschiedene Punkte</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/docks/transfer_docks.cpp" line="425" />
        <source>
Field: thin-plate (the field chosen left %n fold-overs)</source>
        <translation><numerusform>
Feld: Thin-Plate (das gewählte Feld ließ %n Überfaltung zurück)</numerusform><numerusform>
Feld: Thin-Plate (das gewählte Feld ließ %n Überfaltungen zurück)</numerusform></translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="429" />
        <source>
Mask edits: %1 vertices excluded, %2 included</source>
        <translation>
Maskenänderungen: %1 Punkte ausgeschlossen, %2 eingeschlossen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="67" />
        <location filename="../widgets/docks/transfer_docks.cpp" line="347" />
        <source>fitted part</source>
        <translation>angepasster Teil</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="63" />
        <source>alignment</source>
        <translation>Ausrichtung</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="65" />
        <source>displacement field</source>
        <translation>Verschiebungsfeld</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="69" />
        <source>mapping</source>
        <translation>Abbildung</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="71" />
        <source>refine</source>
        <translation>Verfeinerung</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="75" />
        <source>no</source>
        <translation>keiner</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="80" />
        <location filename="../widgets/docks/transfer_docks.cpp" line="91" />
        <location filename="../widgets/docks/transfer_docks.cpp" line="99" />
        <source>Elsewhere</source>
        <translation>Anderswo</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="97" />
        <source>Jaw line</source>
        <translation>Kieferlinie</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="96" />
        <source>Brows</source>
        <translation>Brauen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="95" />
        <source>Nose</source>
        <translation>Nase</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="93" />
        <source>Right eye</source>
        <translation>Rechtes Auge</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="93" />
        <source>Left eye</source>
        <translation>Linkes Auge</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="94" />
        <source>Mouth</source>
        <translation>Mund</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="98" />
        <source>Ears</source>
        <translation>Ohren</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="120" />
        <source>Affine + Shepard</source>
        <translation>Affin + Shepard</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="139" />
        <source>Colour by the distance (mm)</source>
        <translation>Nach dem Abstand färben (mm)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="141" />
        <source>Colour the target view by the distance between the target and the fitted template, in millimetres, over the part the fit covers; the ramp ends at the 99th percentile</source>
        <translation>Die Zielansicht nach dem Abstand zwischen Ziel und angepasster Vorlage färben, in Millimetern, über dem Teil, den die Anpassung abdeckt; die Skala endet beim 99. Perzentil</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="396" />
        <source>%1 landmark pairs, %2 mm apart (RMS) after alignment
%3 of %4 template vertices fitted, %5 carried rigidly
fold-overs: %6 before the refine, %7 after (%8)
distance to the target: mean %9 mm, max %10 mm (%11 % and %12 % of its size)
%13 s</source>
        <translation>%1 Landmarkenpaare, nach dem Ausrichten %2 mm auseinander (RMS)
%3 von %4 Vorlagenpunkten angepasst, %5 starr mitgeführt
Überfaltungen: %6 vor dem Verfeinern, %7 danach (%8)
Abstand zum Ziel: Mittel %9 mm, Maximum %10 mm (%11 % und %12 % seiner Größe)
%13 s</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="422" />
        <source> (re-fit from the %1 stage, the earlier ones reused)</source>
        <translation> (neu angepasst ab der Stufe %1, die früheren wiederverwendet)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="424" />
        <source> (nothing changed: the previous fit reused)</source>
        <translation> (nichts geändert: die vorige Anpassung übernommen)</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/docks/transfer_docks.cpp" line="426" />
        <source>
%n pinned vertices (Fix Correspondence tool, C)</source>
        <translation><numerusform>
%n festgehefteter Punkt (Werkzeug Korrespondenz korrigieren, C)</numerusform><numerusform>
%n festgeheftete Punkte (Werkzeug Korrespondenz korrigieren, C)</numerusform></translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="427" />
        <source>
Stale: a mesh, a landmark, the mask or a pin changed since. Fit again.</source>
        <translation>
Veraltet: seitdem hat sich ein Netz, eine Landmarke, die Maske oder eine Nadel geändert. Erneut anpassen.</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/docks/transfer_docks.cpp" line="441" />
        <source>%1: %n fold-over(s)</source>
        <translation><numerusform>%1: %n Überfaltung</numerusform><numerusform>%1: %n Überfaltungen</numerusform></translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="447" />
        <source>vertex %1</source>
        <translation>Punkt %1</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="383" />
        <source>fitted template: distance to the target</source>
        <translation>angepasste Vorlage: Abstand zum Ziel</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="383" />
        <source>target: distance to the fit</source>
        <translation>Ziel: Abstand zur Anpassung</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="384" />
        <source>mm</source>
        <translation>mm</translation>
    </message>
</context>
<context>
    <name>mien::widgets::DendrogramView</name>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="48" />
        <source>Depth grouping of the head (seed §4.3.1): the height of each merge, by the groups it leaves; click a bar to choose the group count</source>
        <translation>Tiefengruppierung des Kopfes (Vorlage §4.3.1): die Höhe jeder Vereinigung nach den Gruppen, die sie übrig lässt; ein Klick auf einen Balken wählt die Gruppenzahl</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="63" />
        <source>dendrogram after Auto-Rig</source>
        <translation>Dendrogramm nach Auto-Rig</translation>
    </message>
</context>
<context>
    <name>mien::widgets::DetailDock</name>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="48" />
        <location filename="../widgets/docks/detail_dock.cpp" line="382" />
        <location filename="../widgets/docks/detail_dock.cpp" line="631" />
        <source>Detail</source>
        <translation>Detail</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="75" />
        <source>Regions of the template view's mesh, each with its pattern layer</source>
        <translation>Bereiche des Netzes der Vorlagenansicht, jeder mit seiner Musterebene</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="78" />
        <source>Add From Selection</source>
        <translation>Aus Auswahl hinzufügen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="79" />
        <source>A region of the selected vertices (select them with the vertex or brush tools)</source>
        <translation>Ein Bereich aus den gewählten Vertices (mit den Vertex- oder Pinselwerkzeugen wählen)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="80" />
        <source>Grow</source>
        <translation>Erweitern</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="81" />
        <source>Add a ring of neighbours to the region</source>
        <translation>Dem Bereich einen Ring von Nachbarn hinzufügen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="82" />
        <source>Shrink</source>
        <translation>Verkleinern</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="83" />
        <source>Take the border ring off the region</source>
        <translation>Den Randring vom Bereich entfernen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="84" />
        <source>Mirror</source>
        <translation>Spiegeln</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="85" />
        <source>Add the region reflected across the middle of the mesh (left to right)</source>
        <translation>Den an der Mitte des Netzes gespiegelten Bereich hinzufügen (links nach rechts)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="86" />
        <source>Remove</source>
        <translation>Entfernen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="87" />
        <source>Remove the region</source>
        <translation>Den Bereich entfernen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="103" />
        <source>The region's patterns, summed (P = p1 + p2 + ...); untick one to leave it out</source>
        <translation>Die Muster der Region, summiert (P = p1 + p2 + ...); Haken entfernen, um eines auszulassen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="106" />
        <source>Add Pattern</source>
        <translation>Muster hinzufügen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="107" />
        <source>Add a pattern to the region</source>
        <translation>Der Region ein Muster hinzufügen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="108" />
        <source>Remove Pattern</source>
        <translation>Muster entfernen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="109" />
        <source>Remove the selected pattern from the region</source>
        <translation>Das gewählte Muster aus der Region entfernen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="111" />
        <source>Move the selected pattern up the list</source>
        <translation>Das gewählte Muster in der Liste nach oben</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="113" />
        <source>Move the selected pattern down the list</source>
        <translation>Das gewählte Muster in der Liste nach unten</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="127" />
        <source>Forehead wrinkles</source>
        <translation>Stirnfalten</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="127" />
        <source>Eye-corner wrinkles</source>
        <translation>Augenwinkelfalten</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="127" />
        <source>Cheek wrinkles</source>
        <translation>Wangenfalten</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="127" />
        <source>Frown</source>
        <translation>Stirnrunzeln</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="127" />
        <source>Dimple</source>
        <translation>Grübchen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="128" />
        <source>Eye pouch</source>
        <translation>Tränensack</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="128" />
        <location filename="../widgets/docks/detail_dock.cpp" line="134" />
        <source>Formula</source>
        <translation>Formel</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="129" />
        <source>The seed's pattern functions (section 2.3.1), or your own formula</source>
        <translation>Die Musterfunktionen der Vorlage (Abschnitt 2.3.1) oder eine eigene Formel</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="130" />
        <source>Pattern</source>
        <translation>Muster</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="133" />
        <source>A formula in x, y, t, alpha, beta, gamma (muparser syntax); Enter applies it</source>
        <translation>Eine Formel in x, y, t, alpha, beta, gamma (muparser-Syntax); Eingabe wendet sie an</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="138" />
        <source>How many of the function's units span the region</source>
        <translation>Wie viele Einheiten der Funktion den Bereich überspannen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="139" />
        <source>Peak offset in thousandths of the mesh's size; negative sinks</source>
        <translation>Größte Verschiebung in Tausendsteln der Netzgröße; negativ senkt ab</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="143" />
        <source>Extent</source>
        <translation>Ausdehnung</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="144" />
        <source>Amplitude (‰)</source>
        <translation>Amplitude (‰)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="146" />
        <source>None</source>
        <translation>Keine</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="110" />
        <location filename="../widgets/docks/detail_dock.cpp" line="146" />
        <source>Up</source>
        <translation>Nach oben</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="112" />
        <location filename="../widgets/docks/detail_dock.cpp" line="146" />
        <source>Down</source>
        <translation>Nach unten</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="140" />
        <source>Shape α</source>
        <translation>Form α</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="141" />
        <source>Shape β</source>
        <translation>Form β</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="142" />
        <source>Shape γ</source>
        <translation>Form γ</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="146" />
        <source>Left</source>
        <translation>Nach links</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="146" />
        <source>Right</source>
        <translation>Nach rechts</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="146" />
        <source>From the centre</source>
        <translation>Von der Mitte aus</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="147" />
        <source>How the pattern appears as the expression grows, and is erased in reverse (seed Fig. 2.3)</source>
        <translation>Wie das Muster erscheint, während der Ausdruck wächst, und rückwärts gelöscht wird (Abb. 2.3)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="148" />
        <source>Motion</source>
        <translation>Bewegung</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="149" />
        <source>Share of the region's vertices that move in each period (seed section 2.3.2)</source>
        <translation>Anteil der Vertices des Bereichs, die sich in jeder Periode bewegen (Abschnitt 2.3.2)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="150" />
        <source>Valid vertices (%)</source>
        <translation>Gültige Vertices (%)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="151" />
        <source>Turns the pattern layer about the region's normal, in degrees</source>
        <translation>Dreht die Musterebene um die Normale des Bereichs, in Grad</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="152" />
        <source>Moves the pattern layer across the region</source>
        <translation>Verschiebt die Musterebene quer über den Bereich</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="153" />
        <source>Moves the pattern layer up or down the region</source>
        <translation>Verschiebt die Musterebene im Bereich nach oben oder unten</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="154" />
        <source>Scales the pattern layer about its centre (1: fitted to the region)</source>
        <translation>Skaliert die Musterebene um ihre Mitte (1: an die Region angepasst)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="156" />
        <source>How far in from the border the patterns fade in, as a share of the region's depth</source>
        <translation>Wie weit vom Rand her die Muster einblenden, als Anteil der Tiefe der Region</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="157" />
        <source>Layer rotation</source>
        <translation>Ebenendrehung</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="158" />
        <source>Layer offset X</source>
        <translation>Ebenenversatz X</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="159" />
        <source>Layer offset Y</source>
        <translation>Ebenenversatz Y</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="172" />
        <source>Local subdivision of the regions when baking (each level about 4 times the faces)</source>
        <translation>Örtliche Unterteilung der Bereiche beim Backen (jede Stufe etwa die vierfache Flächenzahl)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="175" />
        <source>What drives the intensity: a ramp up and down, a blend shape's weight or a joint's turn in the head's first clip</source>
        <translation>Was die Stärke steuert: eine Rampe auf und ab, das Gewicht einer Blendshape oder die Drehung eines Gelenks im ersten Clip des Kopfes</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="176" />
        <source>Driven by</source>
        <translation>Gesteuert durch</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="177" />
        <source>Subdivision</source>
        <translation>Unterteilung</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="183" />
        <source>Bake</source>
        <translation>Backen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="274" />
        <source>how sharp the folds stand</source>
        <translation>wie scharf die Falten stehen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="275" />
        <source>how many folds cross the brow</source>
        <translation>wie viele Falten die Stirn kreuzen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="279" />
        <location filename="../widgets/docks/detail_dock.cpp" line="285" />
        <location filename="../widgets/docks/detail_dock.cpp" line="290" />
        <source>a multiplier (one knob with the amplitude)</source>
        <translation>ein Faktor (ein Regler mit der Amplitude)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="280" />
        <source>how fast a line fades beside it (negative: a ridge)</source>
        <translation>wie schnell eine Linie daneben abklingt (negativ: ein Grat)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="281" />
        <source>how many lines fan out</source>
        <translation>wie viele Linien sich auffächern</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="286" />
        <source>how close the rings are</source>
        <translation>wie dicht die Ringe liegen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="291" />
        <source>how wide the cross of the frown is at rest</source>
        <translation>wie breit das Kreuz der Stirnfalte in Ruhe ist</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="298" />
        <source>how fast the bumps move across</source>
        <translation>wie schnell die Beulen quer wandern</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="299" />
        <source>how fast the bumps move up</source>
        <translation>wie schnell die Beulen hinauf wandern</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="300" />
        <source>how sharp the bumps are</source>
        <translation>wie scharf die Beulen sind</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="303" />
        <source>your formula</source>
        <translation>Ihrer Formel</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="304" />
        <source>the formula's own parameter</source>
        <translation>ein Parameter der eigenen Formel</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="308" />
        <source>%1 does not appear in %2</source>
        <translation>%1 kommt in %2 nicht vor</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="308" />
        <source>%1: %2, in %3</source>
        <translation>%1: %2, in %3</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="343" />
        <source>Select at least 3 vertices of the template view's head first (Select Vertices or Brush Select)</source>
        <translation>Zuerst mindestens 3 Vertices des Kopfes in der Vorlagenansicht wählen (Vertices wählen oder Pinselauswahl)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="357" />
        <source>Add detail region</source>
        <translation>Detailbereich hinzufügen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="365" />
        <source>Open a head first</source>
        <translation>Zuerst einen Kopf öffnen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="373" />
        <source>Load detail regions</source>
        <translation>Detailbereiche laden</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="399" />
        <source>Grow detail region</source>
        <translation>Detailbereich erweitern</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="399" />
        <source>Shrink detail region</source>
        <translation>Detailbereich verkleinern</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="420" />
        <source>Mirror detail region</source>
        <translation>Detailbereich spiegeln</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="429" />
        <source>Remove detail region</source>
        <translation>Detailbereich entfernen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="467" />
        <source>Add detail pattern</source>
        <translation>Detailmuster hinzufügen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="479" />
        <source>A region keeps at least one pattern: untick it to leave it out, or remove the region</source>
        <translation>Eine Region behält mindestens ein Muster: Haken entfernen, um es auszulassen, oder die Region entfernen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="483" />
        <source>Remove detail pattern</source>
        <translation>Detailmuster entfernen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="496" />
        <source>Reorder detail patterns</source>
        <translation>Detailmuster umordnen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="508" />
        <source>Enable detail pattern</source>
        <translation>Detailmuster einschalten</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="508" />
        <source>Disable detail pattern</source>
        <translation>Detailmuster ausschalten</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="575" />
        <source>Not applied: %1</source>
        <translation>Nicht angewendet: %1</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="578" />
        <source>Edit detail pattern</source>
        <translation>Detailmuster bearbeiten</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="593" />
        <source>%1: %2, %3 vertices</source>
        <translation>%1: %2, %3 Vertices</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="595" />
        <source>no pattern on</source>
        <translation>kein Muster an</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="608" />
        <source>Ramp (up, hold, down)</source>
        <translation>Rampe (auf, halten, ab)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="611" />
        <source>Blend shape %1</source>
        <translation>Blendshape %1</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="613" />
        <source>Joint %1</source>
        <translation>Gelenk %1</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="620" />
        <source>The saved regions do not fit the template view's mesh</source>
        <translation>Die gespeicherten Bereiche passen nicht zum Netz der Vorlagenansicht</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="621" />
        <source>No regions: select vertices, then Add From Selection</source>
        <translation>Keine Bereiche: Vertices wählen, dann Aus Auswahl hinzufügen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="630" />
        <source>%1 regions</source>
        <translation>%1 Bereiche</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="463" />
        <location filename="../widgets/docks/detail_dock.cpp" line="745" />
        <location filename="../widgets/docks/detail_dock.cpp" line="787" />
        <source>Add a region first</source>
        <translation>Zuerst einen Bereich hinzufügen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="160" />
        <source>Layer scale</source>
        <translation>Ebenengröße</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="161" />
        <source>Border falloff</source>
        <translation>Randabfall</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="185" />
        <source>Subdivide the regions and bake the timeline's frames into morph targets: the project's Detail mesh</source>
        <translation>Regionen unterteilen und die Frames der Zeitleiste in Morph-Ziele backen: das Detail-Netz des Projekts</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="186" />
        <source>Bake Maps...</source>
        <translation>Maps backen...</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="188" />
        <source>Bake the patterns at the timeline's time into a normal map and a displacement map (PNG or EXR) for engines' wrinkle maps</source>
        <translation>Die Muster zur Zeit der Zeitleiste in eine Normal-Map und eine Displacement-Map (PNG oder EXR) backen, für die Faltenmaps der Engines</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="195" />
        <source>Bake detail maps</source>
        <translation>Detail-Maps backen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="196" />
        <source>Images (*.png *.exr)</source>
        <translation>Bilder (*.png *.exr)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="732" />
        <source>Move pattern layer</source>
        <translation>Musterebene verschieben</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="733" />
        <source>Turn pattern layer</source>
        <translation>Musterebene drehen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="734" />
        <source>Scale pattern layer</source>
        <translation>Musterebene skalieren</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="752" />
        <source>Detail maps are written as .png or .exr</source>
        <translation>Detail-Maps werden als .png oder .exr geschrieben</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="766" />
        <source>Baking detail maps</source>
        <translation>Detail-Maps werden gebacken</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="771" />
        <source>Wrote %1 and %2 (%3 texels square; the displacement's full scale is %4 units)</source>
        <translation>%1 und %2 geschrieben (%3 Texel im Quadrat; voller Ausschlag der Verschiebung: %4 Einheiten)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="798" />
        <source>Baking detail</source>
        <translation>Details werden gebacken</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="802" />
        <source>Baked %1 frames</source>
        <translation>%1 Bilder gebacken</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="802" />
        <source>Bake detail: %1 frames</source>
        <translation>Details backen: %1 Bilder</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="803" />
        <source>Baked %1 frames; %2 vertices added by subdivision. Export the mesh Detail.</source>
        <translation>%1 Bilder gebacken; %2 Vertices durch Unterteilung hinzugefügt. Das Netz Detail exportieren.</translation>
    </message>
</context>
<context>
    <name>mien::widgets::ExportDialog</name>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="126" />
        <source>Export %1</source>
        <translation>%1 exportieren</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="131" />
        <source>Mesh</source>
        <translation>Netz</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="135" />
        <source>None: the settings below</source>
        <translation>Keine: die Einstellungen unten</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="139" />
        <source>%1 (.%2): %3</source>
        <translation>%1 (.%2): %3</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="146" />
        <source>Writes .%1 files: choose a .%1 file name to use it</source>
        <translation>Schreibt .%1-Dateien: einen .%1-Dateinamen wählen, um es zu nutzen</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="150" />
        <source>Units, axes, influences, names and blend-shape data as the client expects (docs/formats.md, Presets)</source>
        <translation>Einheiten, Achsen, Einflüsse, Namen und Blendshape-Daten, wie das Zielprogramm sie erwartet (docs/formats.md, Presets)</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="151" />
        <source>Preset</source>
        <translation>Voreinstellung</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="153" />
        <source>Normals</source>
        <translation>Normalen</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="154" />
        <source>Write vertex normals (smooth ones are computed when the mesh has none)</source>
        <translation>Punktnormalen schreiben (glatte werden berechnet, wenn das Netz keine hat)</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="155" />
        <source>UVs</source>
        <translation>UVs</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="156" />
        <source>Write texture coordinates when the mesh has them</source>
        <translation>Texturkoordinaten schreiben, wenn das Netz welche hat</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="157" />
        <source>Source vertex ids (glTF)</source>
        <translation>Quellpunkt-Nummern (glTF)</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="158" />
        <source>The _MIEN_VERTEX attribute: lets Mien weld the file's UV seams back to the original vertices</source>
        <translation>Das Attribut _MIEN_VERTEX: damit verschweißt Mien die UV-Nähte der Datei wieder zu den ursprünglichen Punkten</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="159" />
        <source>Sparse blend shapes (glTF)</source>
        <translation>Dünn besetzte Blendshapes (glTF)</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="161" />
        <source>Write each blend shape as the vertices it moves, where that makes the file smaller; off writes every vertex's offset, for a reader without sparse accessors</source>
        <translation>Jedes Blendshape als die Vertices schreiben, die es bewegt, wo das die Datei kleiner macht; aus schreibt den Versatz jedes Vertex, für Leser ohne dünn besetzte Accessors</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="163" />
        <source>Blend-shape normals</source>
        <translation>Blendshape-Normalen</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="165" />
        <source>Each blend shape's normal offsets too, so shapes shade as they move</source>
        <translation>Auch die Normalenversätze jedes Blendshapes, damit Shapes beim Bewegen richtig schattiert werden</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="166" />
        <source>Quantize (glTF, KHR_mesh_quantization)</source>
        <translation>Quantisieren (glTF, KHR_mesh_quantization)</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="169" />
        <source>16-bit positions and offsets, 8-bit normals: about half the size, within 1/65,534 of the head's width; skinned meshes keep float positions</source>
        <translation>16-Bit-Positionen und -Versätze, 8-Bit-Normalen: etwa die halbe Größe, auf 1/65.534 der Kopfbreite genau; geskinnte Netze behalten Gleitkomma-Positionen</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="173" />
        <source>4 (Unity, Godot, three.js)</source>
        <translation>4 (Unity, Godot, three.js)</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="174" />
        <source>8 (Unreal, Blender)</source>
        <translation>8 (Unreal, Blender)</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="175" />
        <source>Every one (FBX; glTF writes 4)</source>
        <translation>Alle (FBX; glTF schreibt 4)</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="176" />
        <source>Bones per vertex: the strongest are kept and their weights renormalised</source>
        <translation>Knochen pro Vertex: die stärksten bleiben, ihre Gewichte werden neu normiert</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="177" />
        <source>Engine-safe names</source>
        <translation>Engine-taugliche Namen</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="180" />
        <source>Only ASCII letters, digits, _ and - in names, and no mesh named like a bone; ARKit names pass unchanged</source>
        <translation>Nur ASCII-Buchstaben, Ziffern, _ und - in Namen, und kein Netz heißt wie ein Knochen; ARKit-Namen bleiben unverändert</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="182" />
        <source>Triangulate (FBX)</source>
        <translation>Triangulieren (FBX)</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="184" />
        <source>Write Mien's triangles, so the engine shades and deforms the triangles Mien showed</source>
        <translation>Mien's Dreiecke schreiben, damit die Engine die Dreiecke schattiert und verformt, die Mien gezeigt hat</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="205" />
        <source>Write</source>
        <translation>Schreiben</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="213" />
        <source>Influences</source>
        <translation>Einflüsse</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="220" />
        <source>The file is read back after writing and the result is reported.</source>
        <translation>Die Datei wird nach dem Schreiben zurückgelesen und das Ergebnis gemeldet.</translation>
    </message>
</context>
<context>
    <name>mien::widgets::ExpressionsDock</name>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="83" />
        <source>Expressions</source>
        <translation>Ausdrücke</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="90" />
        <source>Shape</source>
        <translation>Form</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="90" />
        <source>Weight</source>
        <translation>Gewicht</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="97" />
        <source>The head's blend shapes: double-click a name to rename it; the sliders mix them in the view</source>
        <translation>Die Blendshapes des Kopfes: Doppelklick auf einen Namen benennt um; die Regler mischen sie in der Ansicht</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="114" />
        <source>Add</source>
        <translation>Hinzufügen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="114" />
        <source>A new empty shape to sculpt</source>
        <translation>Eine neue leere Form zum Modellieren</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="115" />
        <source>ARKit-52</source>
        <translation>ARKit-52</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="116" />
        <source>Add the ARKit blend shapes the head lacks (empty), named as captures and engines expect</source>
        <translation>Die fehlenden ARKit-Blendshapes (leer) hinzufügen, benannt wie Aufnahmen und Engines es erwarten</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="117" />
        <source>Duplicate</source>
        <translation>Duplizieren</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="117" />
        <source>A copy of the current shape</source>
        <translation>Eine Kopie der aktuellen Form</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="118" />
        <source>Delete</source>
        <translation>Löschen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="118" />
        <source>Delete the current shape (its clip channels and corrective rules go with it)</source>
        <translation>Die aktuelle Form löschen (ihre Clip-Kanäle und Korrekturregeln gehen mit)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="119" />
        <source>Up</source>
        <translation>Nach oben</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="119" />
        <source>Move the current shape up the list</source>
        <translation>Die aktuelle Form in der Liste nach oben verschieben</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="120" />
        <source>Down</source>
        <translation>Nach unten</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="120" />
        <source>Move the current shape down the list</source>
        <translation>Die aktuelle Form in der Liste nach unten verschieben</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="124" />
        <source>From Files...</source>
        <translation>Aus Dateien...</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="125" />
        <source>Add shapes from mesh files: the head in other poses (one file per expression, as ICT-FaceKit ships them, named after the file), or another scene's blend shapes</source>
        <translation>Formen aus Netzdateien hinzufügen: der Kopf in anderen Posen (eine Datei je Ausdruck, wie ICT-FaceKit sie liefert, nach der Datei benannt) oder die Blendshapes einer anderen Szene</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="138" />
        <source>Sculpt</source>
        <translation>Modellieren</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="138" />
        <source>Drag the head in the template view to shape the current shape (tool S)</source>
        <translation>Den Kopf in der Vorlagenansicht ziehen, um die aktuelle Form zu formen (Werkzeug S)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="140" />
        <source>How far the surface follows a drag, as a fraction of the head's width</source>
        <translation>Wie weit die Oberfläche dem Ziehen folgt, als Anteil der Kopfbreite</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="142" />
        <source>Radius</source>
        <translation>Radius</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="144" />
        <source>Smooth (biharmonic)</source>
        <translation>Glatt (biharmonisch)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="144" />
        <source>Soft (harmonic)</source>
        <translation>Weich (harmonisch)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="145" />
        <source>Smooth keeps the surface round at the grabbed point; soft falls off faster, with a crease</source>
        <translation>Glatt hält die Oberfläche am gegriffenen Punkt rund; weich fällt schneller ab, mit einer Falte</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="146" />
        <source>Falloff</source>
        <translation>Abfall</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="147" />
        <source>Symmetric (mirror across the middle)</source>
        <translation>Symmetrisch (über die Mitte spiegeln)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="149" />
        <source>Edits on one side are mirrored to the other (by closest point, for heads that are not exactly symmetric)</source>
        <translation>Änderungen auf einer Seite werden auf die andere gespiegelt (nach nächstem Punkt, für nicht exakt symmetrische Köpfe)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="153" />
        <source>Split L/R</source>
        <translation>L/R teilen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="153" />
        <source>Replace the current shape by its left and right halves, blended across the middle</source>
        <translation>Die aktuelle Form durch ihre linke und rechte Hälfte ersetzen, über die Mitte überblendet</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="154" />
        <source>Mirror</source>
        <translation>Spiegeln</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="154" />
        <source>The current shape on the other side of the face (_L to _R)</source>
        <translation>Die aktuelle Form auf der anderen Gesichtsseite (_L zu _R)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="155" />
        <source>Corrective</source>
        <translation>Korrektur</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="156" />
        <source>A shape that turns on when the shapes whose sliders are up are all on: sculpt the fix</source>
        <translation>Eine Form, die angeht, wenn alle Formen mit erhobenem Regler an sind: die Korrektur modellieren</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="162" />
        <source>Width of the blend across the middle when splitting, as a fraction of the head's width</source>
        <translation>Breite des Übergangs über die Mitte beim Teilen, als Anteil der Kopfbreite</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="164" />
        <source>Split blend</source>
        <translation>Übergang beim Teilen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="173" />
        <source>Load Take...</source>
        <translation>Aufnahme laden...</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="174" />
        <source>A captured performance (CSV of weights, or Live Link Face): its channels drive the shapes of the same names</source>
        <translation>Eine aufgenommene Performance (CSV mit Gewichten oder Live Link Face): ihre Kanäle treiben die gleichnamigen Formen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="175" />
        <source>Play Take</source>
        <translation>Aufnahme abspielen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="175" />
        <source>Play the performance in the timeline</source>
        <translation>Die Performance in der Zeitleiste abspielen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="177" />
        <source>Smoothing of the take's channels (Gaussian sigma, seconds)</source>
        <translation>Glättung der Kanäle der Aufnahme (Gauß-Sigma, Sekunden)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="180" />
        <source>Smooth (s)</source>
        <translation>Glätten (s)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="183" />
        <source>jawOpen=1.2, mouthSmile_L=0.8</source>
        <translation>jawOpen=1.2, mouthSmile_L=0.8</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="184" />
        <source>Scale channels (or shapes) of the take by name: NAME=GAIN, separated by commas</source>
        <translation>Kanäle (oder Formen) der Aufnahme nach Namen skalieren: NAME=FAKTOR, durch Kommas getrennt</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="185" />
        <source>Gains</source>
        <translation>Verstärkungen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="197" />
        <source>Add shapes from files</source>
        <translation>Formen aus Dateien hinzufügen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="198" />
        <source>Meshes and scenes (%1)</source>
        <translation>Netze und Szenen (%1)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="212" />
        <source>Load Take</source>
        <translation>Aufnahme laden</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="212" />
        <source>Captured performances (*.csv);;All files (*)</source>
        <translation>Aufgenommene Performances (*.csv);;Alle Dateien (*)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="282" />
        <source>Shapes of %1 (%2)</source>
        <translation>Formen von %1 (%2)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="298" />
        <source>Corrective: on by %1</source>
        <translation>Korrekturform: an durch %1</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="300" />
        <source>Follows its drivers</source>
        <translation>Folgt seinen Treibern</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="316" />
        <source>Open a head with blend shapes (or add some)</source>
        <translation>Einen Kopf mit Blendshapes öffnen (oder welche hinzufügen)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="389" />
        <source>Add shape %1</source>
        <translation>Form %1 hinzufügen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="396" />
        <source>Open a head first</source>
        <translation>Zuerst einen Kopf öffnen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="410" />
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/docks/expressions_dock.cpp" line="414" />
        <source>%n shape(s) added</source>
        <translation><numerusform>%n Form hinzugefügt</numerusform><numerusform>%n Formen hinzugefügt</numerusform></translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="415" />
        <source>Refused:</source>
        <translation>Abgelehnt:</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/docks/expressions_dock.cpp" line="420" />
        <source>Add %n shape(s) from files</source>
        <translation><numerusform>%n Form aus Dateien hinzufügen</numerusform><numerusform>%n Formen aus Dateien hinzufügen</numerusform></translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="440" />
        <source>The head has every ARKit shape already</source>
        <translation>Der Kopf hat bereits alle ARKit-Formen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="445" />
        <source>Add %1 ARKit shapes</source>
        <translation>%1 ARKit-Formen hinzufügen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="446" />
        <source>Added %1 empty ARKit shapes: sculpt them, or transfer them from a template</source>
        <translation>%1 leere ARKit-Formen hinzugefügt: modellieren oder von einer Vorlage übertragen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="462" />
        <source>Duplicate shape as %1</source>
        <translation>Form als %1 duplizieren</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="474" />
        <source>Delete shape %1</source>
        <translation>Form %1 löschen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="485" />
        <source>Move shape %1</source>
        <translation>Form %1 verschieben</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="506" />
        <source>Rename shape %1 to %2</source>
        <translation>Form %1 in %2 umbenennen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="530" />
        <source>%1 is part of the corrective %2: delete that first</source>
        <translation>%1 gehört zur Korrekturform %2: diese zuerst löschen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="539" />
        <source>The head has %1 or %2 already</source>
        <translation>Der Kopf hat %1 oder %2 bereits</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="563" />
        <source>Split shape %1</source>
        <translation>Form %1 teilen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="565" />
        <source>Split %1 into %1_L and %1_R</source>
        <translation>%1 in %1_L und %1_R geteilt</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="578" />
        <source>Mirror shape to %1</source>
        <translation>Form nach %1 spiegeln</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="580" />
        <source>%1 replaced by the mirror</source>
        <translation>%1 durch die Spiegelung ersetzt</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="580" />
        <source>Added %1, the mirror</source>
        <translation>%1 (die Spiegelung) hinzugefügt</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="600" />
        <source>Raise the sliders of the two (or more) shapes the corrective fixes, then press Corrective</source>
        <translation>Die Regler der zwei (oder mehr) Formen hochziehen, die die Korrektur behebt, dann Korrektur drücken</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="604" />
        <source>%1 exists: sculpt it with its drivers on</source>
        <translation>%1 existiert: mit eingeschalteten Treibern modellieren</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="612" />
        <source>Add corrective %1</source>
        <translation>Korrekturform %1 hinzufügen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="614" />
        <source>%1 turns on with its drivers: sculpt the fix now (they are at 1)</source>
        <translation>%1 schaltet sich mit seinen Treibern ein: jetzt die Korrektur modellieren (sie stehen auf 1)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="623" />
        <source>Choose (or add) the shape to sculpt</source>
        <translation>Die zu modellierende Form wählen (oder hinzufügen)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="673" />
        <source>Sculpting %1: %2 grabbed, %3 following</source>
        <translation>Modelliere %1: %2 gegriffen, %3 folgen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="709" />
        <source>Sculpt %1</source>
        <translation>%1 modellieren</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="729" />
        <source>Gains take NAME=NUMBER, not '%1'</source>
        <translation>Verstärkungen haben die Form NAME=ZAHL, nicht '%1'</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="737" />
        <source>Cannot use %1: %2</source>
        <translation>%1 nicht verwendbar: %2</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="742" />
        <source>Load take %1</source>
        <translation>Aufnahme %1 laden</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="743" />
        <source>%1: %2 of %3 channels drive shapes, %4 frames over %5 s</source>
        <translation>%1: %2 von %3 Kanälen treiben Formen, %4 Frames über %5 s</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="752" />
        <source>Not matched: %1</source>
        <translation>Nicht zugeordnet: %1</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="757" />
        <source>Gains naming nothing: %1</source>
        <translation>Verstärkungen ohne Ziel: %1</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="761" />
        <source>Did you mean %1 for %2?</source>
        <translation>Meinten Sie %1 für %2?</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="779" />
        <source>Take</source>
        <translation>Aufnahme</translation>
    </message>
</context>
<context>
    <name>mien::widgets::ImportDialog</name>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="25" />
        <source>Centimetres</source>
        <translation>Zentimeter</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="26" />
        <source>Metres</source>
        <translation>Meter</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="27" />
        <source>Millimetres</source>
        <translation>Millimeter</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="28" />
        <source>Inches</source>
        <translation>Zoll</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="29" />
        <source>Custom</source>
        <translation>Eigener Wert</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="41" />
        <source>Every coordinate is multiplied by this on writing</source>
        <translation>Jede Koordinate wird beim Schreiben damit multipliziert</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="42" />
        <source>Every coordinate is multiplied by this on reading</source>
        <translation>Jede Koordinate wird beim Lesen damit multipliziert</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="49" />
        <source>Y up (Maya, Unity, glTF)</source>
        <translation>Y oben (Maya, Unity, glTF)</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="50" />
        <source>Z up (Blender, 3ds Max, Unreal)</source>
        <translation>Z oben (Blender, 3ds Max, Unreal)</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="51" />
        <source>The up axis the file gets</source>
        <translation>Die Hochachse, die die Datei bekommt</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="51" />
        <source>The up axis the file was made with</source>
        <translation>Die Hochachse, mit der die Datei erstellt wurde</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="58" />
        <source>Write in</source>
        <translation>Schreiben in</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="58" />
        <source>File units</source>
        <translation>Einheiten der Datei</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="59" />
        <source>Scale</source>
        <translation>Maßstab</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="60" />
        <source>Up axis</source>
        <translation>Hochachse</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="81" />
        <source>Template</source>
        <translation>Vorlage</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="82" />
        <source>Target</source>
        <translation>Ziel</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="83" />
        <source>Result (target with the transferred expressions)</source>
        <translation>Ergebnis (Ziel mit den übertragenen Ausdrücken)</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="84" />
        <source>Rig (the automatic rig, with its clips)</source>
        <translation>Rig (das automatische Rig mit seinen Clips)</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="85" />
        <source>Detail (the baked detail patterns, one morph target per frame)</source>
        <translation>Detail (die gebackenen Detailmuster, ein Morph-Target pro Bild)</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="86" />
        <source>Tears (the head with its baked tears)</source>
        <translation>Tränen (der Kopf mit seinen gebackenen Tränen)</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="91" />
        <source>Import %1</source>
        <translation>%1 importieren</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="96" />
        <source>Template: the face with the expressions to copy. Target: the new character head.</source>
        <translation>Vorlage: das Gesicht mit den zu kopierenden Ausdrücken. Ziel: der neue Charakterkopf.</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="97" />
        <source>Import as</source>
        <translation>Importieren als</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="99" />
        <source>Embed in the project file</source>
        <translation>In die Projektdatei einbetten</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="100" />
        <source>Store the mesh inside the .mien file instead of a reference to this file</source>
        <translation>Das Netz in der .mien-Datei speichern statt eines Verweises auf diese Datei</translation>
    </message>
</context>
<context>
    <name>mien::widgets::LandmarkDock</name>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="80" />
        <source>Landmarks</source>
        <translation>Landmarken</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="87" />
        <source>Landmark</source>
        <translation>Landmarke</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="92" />
        <source>The active landmark is placed by the next click in a view (Place Landmarks tool, L)</source>
        <translation>Die aktive Landmarke wird mit dem nächsten Klick in eine Ansicht gesetzt (Werkzeug Landmarken setzen, L)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="101" />
        <source>Auto</source>
        <translation>Automatisch</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="101" />
        <source>Place every missing landmark of the active view automatically from the other mesh's, in the background; the doubtful ones are marked and listed first (Ctrl+Shift+L)</source>
        <translation>Jede fehlende Landmarke der aktiven Ansicht automatisch von denen des anderen Netzes setzen, im Hintergrund; die zweifelhaften werden markiert und zuerst aufgeführt (Strg+Umschalt+L)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="104" />
        <source>Ctrl+Shift+L</source>
        <translation>Ctrl+Shift+L</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="105" />
        <source>Mirror</source>
        <translation>Spiegeln</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="105" />
        <source>Place missing landmarks of the active view from their mirror partners</source>
        <translation>Fehlende Landmarken der aktiven Ansicht von ihren Spiegelpartnern setzen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="107" />
        <source>Suggest</source>
        <translation>Vorschlagen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="107" />
        <source>Place the active view's missing landmarks from the other mesh, by the alignment of the pairs placed</source>
        <translation>Die fehlenden Landmarken der aktiven Ansicht vom anderen Netz übernehmen, ausgerichtet an den gesetzten Paaren</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="108" />
        <source>Remove</source>
        <translation>Entfernen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="115" />
        <source>Import...</source>
        <translation>Importieren...</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="116" />
        <source>Read a landmark file (JSON) for the active view's mesh</source>
        <translation>Eine Landmarkendatei (JSON) für das Netz der aktiven Ansicht lesen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="117" />
        <source>Export...</source>
        <translation>Exportieren...</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="118" />
        <source>Write the active view's landmarks as JSON</source>
        <translation>Die Landmarken der aktiven Ansicht als JSON schreiben</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/docks/landmark_dock.cpp" line="137" />
        <source>%n landmark(s) placed from the mirror side</source>
        <translation><numerusform>%n Landmarke von der Spiegelseite gesetzt</numerusform><numerusform>%n Landmarken von der Spiegelseite gesetzt</numerusform></translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/docks/landmark_dock.cpp" line="141" />
        <source>%n landmark(s) suggested from the alignment</source>
        <translation><numerusform>%n Landmarke aus der Ausrichtung vorgeschlagen</numerusform><numerusform>%n Landmarken aus der Ausrichtung vorgeschlagen</numerusform></translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="142" />
        <source>Place at least three landmarks on both meshes first</source>
        <translation>Zuerst mindestens drei Landmarken auf beiden Netzen setzen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="168" />
        <source>Landmark files (*.json *.pp *.csv);;Mien or ICT-FaceKit JSON (*.json);;MeshLab picked points (*.pp);;CSV (*.csv)</source>
        <translation>Landmarkendateien (*.json *.pp *.csv);;Mien- oder ICT-FaceKit-JSON (*.json);;MeshLab-Punkte (*.pp);;CSV (*.csv)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="174" />
        <source>Mien landmarks (*.json)</source>
        <translation>Mien-Landmarken (*.json)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="174" />
        <source>ICT-FaceKit vertex indices (*.json)</source>
        <translation>ICT-FaceKit-Punktindizes (*.json)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="175" />
        <source>MeshLab picked points (*.pp)</source>
        <translation>MeshLab-Punkte (*.pp)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="175" />
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="213" />
        <source>Remove %1</source>
        <translation>%1 entfernen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="167" />
        <source>Import landmarks</source>
        <translation>Landmarken importieren</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="108" />
        <source>Remove the selected landmarks from the active view (Delete)</source>
        <translation>Die gewählten Landmarken aus der aktiven Ansicht entfernen (Entf)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="112" />
        <source>Clear</source>
        <translation>Leeren</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="112" />
        <source>Remove every landmark of the active view (Undo brings them back)</source>
        <translation>Alle Landmarken der aktiven Ansicht entfernen (Rückgängig holt sie zurück)</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/docks/landmark_dock.cpp" line="146" />
        <source>%n landmark(s) removed from the %1</source>
        <translation><numerusform>%n Landmarke von: %1 entfernt</numerusform><numerusform>%n Landmarken von: %1 entfernt</numerusform></translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/docks/landmark_dock.cpp" line="151" />
        <source>%n landmark(s) removed from the %1; Undo brings them back</source>
        <translation><numerusform>%n Landmarke von: %1 entfernt; Rückgängig holt sie zurück</numerusform><numerusform>%n Landmarken von: %1 entfernt; Rückgängig holt sie zurück</numerusform></translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="152" />
        <source>The %1 has no landmarks</source>
        <translation>%1: keine Landmarken</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="171" />
        <location filename="../widgets/docks/landmark_dock.cpp" line="186" />
        <source>Mien</source>
        <translation>Mien</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="177" />
        <source>Export landmarks</source>
        <translation>Landmarken exportieren</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/docks/landmark_dock.cpp" line="213" />
        <source>Remove %n landmark(s)</source>
        <translation><numerusform>%n Landmarke entfernen</numerusform><numerusform>%n Landmarken entfernen</numerusform></translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="224" />
        <source>Clear the %1's landmarks</source>
        <translation>Landmarken leeren: %1</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="259" />
        <source>position</source>
        <translation>Position</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="262" />
        <source>%1 (%2 %)</source>
        <translation>%1 (%2 %)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="265" />
        <source>Placed automatically, %1 % sure: needs a look (%2)</source>
        <translation>Automatisch gesetzt, zu %1 % sicher: bitte prüfen (%2)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="266" />
        <source>Placed automatically, %1 % sure</source>
        <translation>Automatisch gesetzt, zu %1 % sicher</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="270" />
        <source>Placed (vertex %1)</source>
        <translation>Gesetzt (Punkt %1)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="270" />
        <source>Not placed</source>
        <translation>Nicht gesetzt</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="281" />
        <source>Template: %1 placed, target: %2 placed</source>
        <translation>Vorlage: %1 gesetzt, Ziel: %2 gesetzt</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="368" />
        <source>Every landmark is placed on the %1</source>
        <translation>Alle Landmarken sind gesetzt (%1)</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/docks/landmark_dock.cpp" line="383" />
        <source>Mirror %n landmark(s)</source>
        <translation><numerusform>%n Landmarke spiegeln</numerusform><numerusform>%n Landmarken spiegeln</numerusform></translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/docks/landmark_dock.cpp" line="402" />
        <source>Suggest %n landmark(s)</source>
        <translation><numerusform>%n Landmarke vorschlagen</numerusform><numerusform>%n Landmarken vorschlagen</numerusform></translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="413" />
        <source>Open a %1 first</source>
        <translation>Zuerst eine %1 öffnen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="417" />
        <source>Place or import at least 4 landmarks on the %1 first: Auto places the %2's from them</source>
        <translation>Zuerst mindestens 4 Landmarken auf %1 setzen oder importieren: Automatisch setzt die von %2 aus ihnen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="424" />
        <source>Placing landmarks</source>
        <translation>Landmarken werden gesetzt</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/docks/landmark_dock.cpp" line="431" />
        <source>%n landmark(s) placed automatically</source>
        <translation><numerusform>%n Landmarke automatisch gesetzt</numerusform><numerusform>%n Landmarken automatisch gesetzt</numerusform></translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/docks/landmark_dock.cpp" line="432" />
        <source>%n need(s) a look</source>
        <translation><numerusform>%n sollte geprüft werden</numerusform><numerusform>%n sollten geprüft werden</numerusform></translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="434" />
        <source>The mouth looks open: the template is fitted with its mouth as it is, so the lips, chin and jaw line need a look</source>
        <translation>Der Mund wirkt geöffnet: die Vorlage wird mit ihrem Mund angepasst, wie er ist; Lippen, Kinn und Kieferlinie bitte prüfen</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/docks/landmark_dock.cpp" line="459" />
        <source>Place %n landmark(s) automatically</source>
        <translation><numerusform>%n Landmarke automatisch setzen</numerusform><numerusform>%n Landmarken automatisch setzen</numerusform></translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="472" />
        <source>Import landmarks for the %1</source>
        <translation>Landmarken importieren (%1)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="485" />
        <source>The %1 has no landmarks to export</source>
        <translation>Keine Landmarken zu exportieren (%1)</translation>
    </message>
</context>
<context>
    <name>mien::widgets::LandmarkTool</name>
    <message>
        <location filename="../widgets/viewport/landmark_tool.cpp" line="18" />
        <source>Place landmarks</source>
        <translation>Landmarken setzen</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/landmark_tool.cpp" line="21" />
        <source>Choose a landmark in the Landmarks panel, then click the surface</source>
        <translation>Eine Landmarke im Bedienfeld Landmarken wählen, dann auf die Oberfläche klicken</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/landmark_tool.cpp" line="22" />
        <source>Click to place %1; drag a marker to move it</source>
        <translation>Klicken setzt %1; eine Markierung ziehen verschiebt sie</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/landmark_tool.cpp" line="33" />
        <source>%1: placed (drag its marker to move it)</source>
        <translation>%1: gesetzt (Markierung ziehen, um sie zu verschieben)</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/landmark_tool.cpp" line="33" />
        <source>Click to place %1</source>
        <translation>Klicken, um %1 zu setzen</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/landmark_tool.cpp" line="78" />
        <source>Place %1 on the %2</source>
        <translation>%1 setzen (%2)</translation>
    </message>
</context>
<context>
    <name>mien::widgets::LassoSelectTool</name>
    <message>
        <location filename="../widgets/viewport/selection_tools.cpp" line="166" />
        <source>Lasso select</source>
        <translation>Lasso-Auswahl</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/selection_tools.cpp" line="169" />
        <source>Drag a loop around vertices to select them; Shift adds, Ctrl removes, Escape cancels the loop</source>
        <translation>Eine Schleife um Vertices ziehen, um sie zu wählen; Umschalt fügt hinzu, Strg entfernt, Esc bricht ab</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/selection_tools.cpp" line="240" />
        <source>Lasso deselect %1 vertices</source>
        <translation>Lasso: %1 Vertices abwählen</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/selection_tools.cpp" line="240" />
        <source>Lasso select %1 vertices</source>
        <translation>Lasso: %1 Vertices wählen</translation>
    </message>
</context>
<context>
    <name>mien::widgets::LayerTool</name>
    <message>
        <location filename="../widgets/viewport/layer_tool.cpp" line="22" />
        <source>Move pattern layer</source>
        <translation>Musterebene verschieben</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/layer_tool.cpp" line="25" />
        <source>Drag inside the Detail region's square to move its pattern layer, the ring to turn it, a corner to scale it (Shift turns, Ctrl scales)</source>
        <translation>Im Quadrat der Detailregion ziehen verschiebt ihre Musterebene, am Ring dreht, an einer Ecke skaliert (Umschalt dreht, Strg skaliert)</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/layer_tool.cpp" line="70" />
        <source>Choose a region in the Detail panel, with the panel shown, to move its pattern layer</source>
        <translation>Eine Region im Detail-Bedienfeld wählen (Bedienfeld sichtbar), um ihre Musterebene zu bewegen</translation>
    </message>
</context>
<context>
    <name>mien::widgets::MainWindow</name>
    <message>
        <location filename="../widgets/main_window.cpp" line="147" />
        <location filename="../widgets/main_window.cpp" line="775" />
        <source>Mien</source>
        <translation>Mien</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="126" />
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="127" />
        <source>Stop the running job; the project stays as it was</source>
        <translation>Laufenden Auftrag anhalten; das Projekt bleibt unverändert</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="147" />
        <location filename="../widgets/main_window.cpp" line="591" />
        <source>Cancelled</source>
        <translation>Abgebrochen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="184" />
        <source>Undo History</source>
        <translation>Verlauf</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="187" />
        <source>&lt;start&gt;</source>
        <translation>&lt;Anfang&gt;</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="188" />
        <source>Every change to the project; click a step to go back to it</source>
        <translation>Jede Änderung am Projekt; ein Klick auf einen Schritt kehrt zu ihm zurück</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="249" />
        <source>Workflow</source>
        <translation>Arbeitsablauf</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="279" />
        <source>Landmarks</source>
        <translation>Landmarken</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="279" />
        <source>Fit</source>
        <translation>Anpassen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="279" />
        <source>Transfer</source>
        <translation>Übertragung</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="279" />
        <source>Rig</source>
        <translation>Rig</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="279" />
        <source>Export</source>
        <translation>Export</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/main_window.cpp" line="289" />
        <source>%n landmark pair(s) on the template and the target</source>
        <translation><numerusform>%n Landmarkenpaar auf Vorlage und Ziel</numerusform><numerusform>%n Landmarkenpaare auf Vorlage und Ziel</numerusform></translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="290" />
        <source>Place landmarks named alike on both heads: %1 pairs, %2 needed (Landmarks panel)</source>
        <translation>Gleich benannte Landmarken auf beide Köpfe setzen: %1 Paare, %2 nötig (Bereich Landmarken)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="295" />
        <source>The fit is current</source>
        <translation>Die Anpassung ist aktuell</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="296" />
        <source>The fit is stale: a head, landmark, mask or pin changed; Fit again</source>
        <translation>Die Anpassung ist veraltet: ein Kopf, eine Landmarke, die Maske oder eine Nadel hat sich geändert; erneut anpassen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="297" />
        <source>Fit the template to the target (Fit panel, Ctrl+Shift+F)</source>
        <translation>Die Vorlage an das Ziel anpassen (Bereich Anpassung, Strg+Umschalt+F)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="300" />
        <source>The expressions are transferred to the target</source>
        <translation>Die Ausdrücke sind auf das Ziel übertragen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="301" />
        <source>Transfer the template's expressions to the target (Transfer panel)</source>
        <translation>Die Ausdrücke der Vorlage auf das Ziel übertragen (Bereich Übertragung)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="304" />
        <source>The head is rigged</source>
        <translation>Der Kopf ist geriggt</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="304" />
        <source>Rig the head with bones (Bones panel, Ctrl+Shift+R)</source>
        <translation>Den Kopf mit Knochen riggen (Bereich Knochen, Strg+Umschalt+R)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="307" />
        <source>Exported since the last change</source>
        <translation>Seit der letzten Änderung exportiert</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="308" />
        <source>Export the result or the rig for your DCC tool or engine (Ctrl+E)</source>
        <translation>Das Ergebnis oder das Rig für Ihr DCC-Werkzeug oder Ihre Engine exportieren (Strg+E)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="329" />
        <source>Main</source>
        <translation>Haupt</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="356" />
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="357" />
        <source>&amp;Open...</source>
        <translation>Ö&amp;ffnen...</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="361" />
        <source>Open mesh, scene or project</source>
        <translation>Netz, Szene oder Projekt öffnen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="362" />
        <source>Meshes, scenes and projects</source>
        <translation>Netze, Szenen und Projekte</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="367" />
        <source>Open a head mesh or scene (OBJ, glTF, FBX, DAE, PLY, STL, OFF) or a Mien project</source>
        <translation>Ein Kopfnetz oder eine Szene (OBJ, glTF, FBX, DAE, PLY, STL, OFF) oder ein Mien-Projekt öffnen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="368" />
        <source>&amp;Import...</source>
        <translation>&amp;Importieren...</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="369" />
        <source>Ctrl+I</source>
        <translation>Ctrl+I</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="370" />
        <source>Add a mesh to the project as the template or the target, with its units and up axis</source>
        <translation>Ein Netz als Vorlage oder Ziel zum Projekt hinzufügen, mit seinen Einheiten und seiner Hochachse</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="371" />
        <source>Open &amp;Recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="373" />
        <source>Open &amp;Sample Head</source>
        <translation>&amp;Beispielkopf öffnen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="376" />
        <source>Show the built-in procedural sample head</source>
        <translation>Den eingebauten prozeduralen Beispielkopf zeigen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="377" />
        <source>&amp;Save Project</source>
        <translation>Projekt &amp;speichern</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="379" />
        <source>Save the project (.mien): meshes by reference, landmarks and options</source>
        <translation>Das Projekt speichern (.mien): Netze als Verweis, Landmarken und Einstellungen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="380" />
        <source>Save Project &amp;As...</source>
        <translation>Projekt speichern &amp;unter...</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="382" />
        <location filename="../widgets/main_window.cpp" line="729" />
        <location filename="../widgets/main_window.cpp" line="785" />
        <source>Save project</source>
        <translation>Projekt speichern</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="382" />
        <location filename="../widgets/main_window.cpp" line="729" />
        <location filename="../widgets/main_window.cpp" line="785" />
        <source>Mien projects (*.mien)</source>
        <translation>Mien-Projekte (*.mien)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="386" />
        <source>&amp;Export...</source>
        <translation>&amp;Exportieren...</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="387" />
        <source>Ctrl+E</source>
        <translation>Ctrl+E</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="388" />
        <source>Write the scene as glTF/GLB, FBX, OBJ, PLY, STL or DAE</source>
        <translation>Die Szene als glTF/GLB, FBX, OBJ, PLY, STL oder DAE schreiben</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="390" />
        <source>&amp;Preferences...</source>
        <translation>&amp;Einstellungen...</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="393" />
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="401" />
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="402" />
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="404" />
        <source>&amp;Redo</source>
        <translation>&amp;Wiederholen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="409" />
        <source>Clear &amp;Selection</source>
        <translation>Auswahl &amp;aufheben</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="412" />
        <source>Clear selection</source>
        <translation>Auswahl aufheben</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="569" />
        <source>%1 (starting again with the newest settings)</source>
        <translation>%1 (beginnt neu mit den neuesten Einstellungen)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="766" />
        <source>Exported %1 (%2; %3 kB)</source>
        <translation>%1 exportiert (%2; %3 kB)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="334" />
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
        <source>&amp;Bones</source>
        <translation>&amp;Knochen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="47" />
        <source>Draw the skeleton over the surface</source>
        <translation>Das Skelett über der Oberfläche zeichnen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="48" />
        <source>&amp;Colour By</source>
        <translation>&amp;Einfärben nach</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="49" />
        <source>Colour the surface by a per-vertex quantity, with a legend</source>
        <translation>Die Oberfläche nach einer Größe je Punkt einfärben, mit Legende</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="53" />
        <source>Front View</source>
        <translation>Vorderansicht</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="54" />
        <source>Side View</source>
        <translation>Seitenansicht</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="55" />
        <source>Top View</source>
        <translation>Draufsicht</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="57" />
        <source>&amp;Split View</source>
        <translation>&amp;Geteilte Ansicht</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="59" />
        <source>Ctrl+T</source>
        <translation>Ctrl+T</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="60" />
        <source>Template and target side by side</source>
        <translation>Vorlage und Ziel nebeneinander</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="62" />
        <source>&amp;Link Cameras</source>
        <translation>Kameras &amp;koppeln</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="65" />
        <source>Ctrl+L</source>
        <translation>Ctrl+L</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="66" />
        <source>Navigating one view moves the other the same way</source>
        <translation>Die Navigation in einer Ansicht bewegt die andere genauso</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="69" />
        <source>&amp;Panels</source>
        <translation>&amp;Bedienfelder</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="73" />
        <source>&amp;Reset Layout</source>
        <translation>Anordnung &amp;zurücksetzen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="83" />
        <source>&amp;Tools</source>
        <translation>&amp;Werkzeuge</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="88" />
        <source>Select &amp;Vertices</source>
        <translation>&amp;Punkte auswählen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="88" />
        <source>Select F&amp;aces</source>
        <translation>&amp;Flächen auswählen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="88" />
        <source>&amp;Brush Select</source>
        <translation>&amp;Pinselauswahl</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="89" />
        <source>Lass&amp;o Select</source>
        <translation>Lass&amp;o-Auswahl</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="89" />
        <source>Place &amp;Landmarks</source>
        <translation>&amp;Landmarken setzen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="89" />
        <source>Fix &amp;Correspondence</source>
        <translation>&amp;Korrespondenz korrigieren</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="90" />
        <source>&amp;Pose Bones</source>
        <translation>Knochen &amp;posieren</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="90" />
        <source>Pattern La&amp;yer</source>
        <translation>Musterebe&amp;ne</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="90" />
        <source>&amp;Sculpt Expression</source>
        <translation>Ausdruck &amp;modellieren</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="339" />
        <source>Tools</source>
        <translation>Werkzeuge</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="419" />
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="420" />
        <source>&amp;About Mien</source>
        <translation>Ü&amp;ber Mien</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="421" />
        <source>About Mien</source>
        <translation>Über Mien</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="422" />
        <source>Mien: facial rigging and expression retargeting.
Navigation: Alt+left or middle drag orbits, Alt+middle or Shift+middle pans, the wheel or Alt+right zooms, F frames.</source>
        <translation>Mien: Gesichts-Rigging und Übertragung von Ausdrücken.
Navigation: Alt+links oder mittlere Maustaste ziehen dreht, Alt+Mitte oder Umschalt+Mitte verschiebt, das Mausrad oder Alt+rechts zoomt, F passt ein.</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="442" />
        <source>Undo %1 (Ctrl+Z)</source>
        <translation>%1 rückgängig machen (Strg+Z)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="442" />
        <source>Redo %1 (Ctrl+Shift+Z)</source>
        <translation>%1 wiederherstellen (Strg+Umschalt+Z)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="434" />
        <source>Undo</source>
        <translation>Rückgängig</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="434" />
        <source>Redo</source>
        <translation>Wiederherstellen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="475" />
        <source>Nothing</source>
        <translation>Nichts</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="481" />
        <source>Blend Shape %1</source>
        <translation>Blendshape %1</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="485" />
        <source>%1: offset</source>
        <translation>%1: Versatz</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="513" />
        <source>%1 meshes, %2 vertices, %3 faces</source>
        <translation>%1 Netze, %2 Punkte, %3 Flächen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="517" />
        <source> | target: %1 vertices, %2 faces</source>
        <translation> | Ziel: %1 Punkte, %2 Flächen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="532" />
        <source>Nothing selected</source>
        <translation>Nichts ausgewählt</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="534" />
        <source>Face %1 selected</source>
        <translation>Fläche %1 ausgewählt</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="535" />
        <source>%1 faces selected</source>
        <translation>%1 Flächen ausgewählt</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="537" />
        <source>Vertex %1 selected</source>
        <translation>Punkt %1 ausgewählt</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="539" />
        <source>%1 vertices selected</source>
        <translation>%1 Punkte ausgewählt</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="560" />
        <source>Untitled</source>
        <translation>Unbenannt</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="561" />
        <source>%1%2 - Mien</source>
        <translation>%1%2 - Mien</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="647" />
        <location filename="../widgets/main_window.cpp" line="648" />
        <source>Import of %1 cancelled</source>
        <translation>Import von %1 abgebrochen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="653" />
        <source>Import %1 as %2</source>
        <translation>%1 als %2 importieren</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="657" />
        <source>the fit</source>
        <translation>die Anpassung</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="658" />
        <source>removed what was made from the old head: %1</source>
        <translation>aus dem alten Kopf Erzeugtes entfernt: %1</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/main_window.cpp" line="661" />
        <source>%n landmark(s), mask edit(s) or pin(s) on vertices the new head lacks dropped</source>
        <translation><numerusform>%n Landmarke, Maskenänderung oder Nadel an Punkten, die der neue Kopf nicht hat, verworfen</numerusform><numerusform>%n Landmarken, Maskenänderungen oder Nadeln an Punkten, die der neue Kopf nicht hat, verworfen</numerusform></translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="664" />
        <source>Opened %1; %2 (Undo brings them back)</source>
        <translation>%1 geöffnet; %2 (Rückgängig holt sie zurück)</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/main_window.cpp" line="681" />
        <source>%n landmark(s)</source>
        <translation><numerusform>%n Landmarke</numerusform><numerusform>%n Landmarken</numerusform></translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/main_window.cpp" line="682" />
        <source>%n mask edit(s)</source>
        <translation><numerusform>%n Maskenänderung</numerusform><numerusform>%n Maskenänderungen</numerusform></translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/main_window.cpp" line="683" />
        <source>%n correspondence pin(s)</source>
        <translation><numerusform>%n Korrespondenznadel</numerusform><numerusform>%n Korrespondenznadeln</numerusform></translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="684" />
        <source>the detail regions</source>
        <translation>die Detailregionen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="685" />
        <source>the tears</source>
        <translation>die Tränen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="686" />
        <source>Replace the %1</source>
        <translation>Ersetzen: %1</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="687" />
        <source>The new %1 numbers its vertices differently from the one it replaces, which has %2.</source>
        <translation>Das neue Netz (%1) nummeriert seine Punkte anders als das ersetzte, zu dem gehören: %2.</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="695" />
        <source>Clear</source>
        <translation>Leeren</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="696" />
        <source>Keep</source>
        <translation>Behalten</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="706" />
        <source>Import mesh or scene</source>
        <translation>Netz oder Szene importieren</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="707" />
        <source>Meshes and scenes</source>
        <translation>Netze und Szenen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="754" />
        <source>Nothing to export: the project has no %1</source>
        <translation>Nichts zu exportieren: das Projekt hat kein %1</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="775" />
        <source>The project has unsaved changes.</source>
        <translation>Das Projekt hat ungespeicherte Änderungen.</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="777" />
        <source>Save them first, discard them, or go back to the project?</source>
        <translation>Zuerst speichern, verwerfen oder zurück zum Projekt?</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="812" />
        <source>Restoring</source>
        <translation>Stelle wieder her</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="814" />
        <source>Restored the unsaved work</source>
        <translation>Ungesicherte Arbeit wiederhergestellt</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="817" />
        <source>Restore unsaved work</source>
        <translation>Ungesicherte Arbeit wiederherstellen</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="818" />
        <source>restored work</source>
        <translation>wiederhergestellte Arbeit</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="572" />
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
        <location filename="../widgets/main_window.cpp" line="599" />
        <source>Building sample</source>
        <translation>Beispiel wird erzeugt</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="614" />
        <source>Showing the sample head</source>
        <translation>Zeige den Beispielkopf</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="616" />
        <source>sample head</source>
        <translation>Beispielkopf</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="625" />
        <source>Opening project</source>
        <translation>Öffne Projekt</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="627" />
        <location filename="../widgets/main_window.cpp" line="644" />
        <location filename="../widgets/main_window.cpp" line="663" />
        <source>Opened %1</source>
        <translation>%1 geöffnet</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="641" />
        <source>Importing</source>
        <translation>Importiere</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="691" />
        <source>Clear starts the new head afresh. Keep moves each of them to the new head's vertex nearest its old place (for a re-topology or re-sculpt of the same head, where it was); what has no vertex near goes. Either way the fit and the results made from the old head are removed; Undo brings everything back.</source>
        <translation>Leeren beginnt den neuen Kopf von vorn. Behalten setzt jedes davon auf den Punkt des neuen Kopfes, der seinem alten Ort am nächsten liegt (für eine neue Topologie oder ein Nachmodellieren desselben Kopfes an derselben Stelle); was keinen Punkt in der Nähe hat, entfällt. In beiden Fällen werden die Anpassung und die aus dem alten Kopf gemachten Ergebnisse entfernt; Rückgängig bringt alles zurück.</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="716" />
        <source>Saving</source>
        <translation>Speichere</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="718" />
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="741" />
        <source>Nothing to export</source>
        <translation>Nichts zu exportieren</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="744" />
        <source>Export scene</source>
        <translation>Szene exportieren</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="745" />
        <source>Scene files</source>
        <translation>Szenendateien</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="761" />
        <source>Exporting</source>
        <translation>Exportiere</translation>
    </message>
</context>
<context>
    <name>mien::widgets::PinTool</name>
    <message>
        <location filename="../widgets/viewport/pin_tool.cpp" line="15" />
        <source>Fix correspondence</source>
        <translation>Korrespondenz korrigieren</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/pin_tool.cpp" line="18" />
        <source>In the target view: drag a point of the fit to where it belongs; Ctrl+click a pin to remove it</source>
        <translation>In der Zielansicht: einen Punkt der Anpassung dorthin ziehen, wo er hingehört; Strg+Klick auf eine Nadel entfernt sie</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/pin_tool.cpp" line="32" />
        <source>Fix the correspondence in the target view</source>
        <translation>Die Korrespondenz in der Zielansicht korrigieren</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/pin_tool.cpp" line="36" />
        <source>Fit first (Correspondence panel)</source>
        <translation>Zuerst anpassen (Bereich Korrespondenz)</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/pin_tool.cpp" line="50" />
        <source>Press on the surface</source>
        <translation>Auf die Oberfläche drücken</translation>
    </message>
</context>
<context>
    <name>mien::widgets::PoseTool</name>
    <message>
        <location filename="../widgets/viewport/pose_tool.cpp" line="28" />
        <source>Pose bones</source>
        <translation>Knochen posieren</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/pose_tool.cpp" line="31" />
        <source>Select a joint in the Bones panel, then drag a ring around it to turn it (red X, green Y, blue Z)</source>
        <translation>Ein Gelenk im Knochen-Bedienfeld wählen, dann einen Ring darum ziehen, um es zu drehen (rot X, grün Y, blau Z)</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/pose_tool.cpp" line="70" />
        <source>Select a joint in the Bones panel, with the rig shown in the template view</source>
        <translation>Ein Gelenk im Knochen-Bedienfeld wählen, mit dem Rig in der Vorlagenansicht</translation>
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
        <source>%L1 vertices</source>
        <translation>%L1 Punkte</translation>
    </message>
    <message>
        <location filename="../widgets/docks/scene_dock.cpp" line="33" />
        <source>%L1 vertices, %L2 faces</source>
        <translation>%L1 Punkte, %L2 Flächen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/scene_dock.cpp" line="44" />
        <source>clip, %1 s</source>
        <translation>Clip, %1 s</translation>
    </message>
    <message>
        <location filename="../widgets/docks/scene_dock.cpp" line="35" />
        <source>Blend shapes</source>
        <translation>Blendshapes</translation>
    </message>
    <message>
        <location filename="../widgets/docks/scene_dock.cpp" line="40" />
        <source>Bones</source>
        <translation>Knochen</translation>
    </message>
</context>
<context>
    <name>mien::widgets::SculptTool</name>
    <message>
        <location filename="../widgets/viewport/sculpt_tool.cpp" line="12" />
        <source>Sculpt expression</source>
        <translation>Ausdruck modellieren</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/sculpt_tool.cpp" line="15" />
        <source>Drag a point of the head (or of the selection) to shape the expression; the circle is the region that follows</source>
        <translation>Einen Punkt des Kopfes (oder der Auswahl) ziehen, um den Ausdruck zu formen; der Kreis ist der Bereich, der folgt</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/sculpt_tool.cpp" line="27" />
        <source>Sculpt in the template view</source>
        <translation>In der Vorlagenansicht modellieren</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/sculpt_tool.cpp" line="32" />
        <source>Press on the head</source>
        <translation>Auf den Kopf drücken</translation>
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
    <name>mien::widgets::TearsDock</name>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="45" />
        <location filename="../widgets/docks/tears_dock.cpp" line="456" />
        <location filename="../widgets/docks/tears_dock.cpp" line="461" />
        <source>Tears</source>
        <translation>Tränen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="77" />
        <source>Left eye</source>
        <translation>Linkes Auge</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="78" />
        <source>Right eye</source>
        <translation>Rechtes Auge</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="79" />
        <source>Where new tears start: the eye's lower-lid landmark, else its outer corner</source>
        <translation>Wo neue Tränen beginnen: am Landmark des Unterlids, sonst am äußeren Augenwinkel</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="80" />
        <source>Add Shedding Tear</source>
        <translation>Laufende Träne hinzufügen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="81" />
        <source>A tear that runs down the skin from the eye (seed section 3.3.2)</source>
        <translation>Eine Träne, die vom Auge über die Haut herabläuft (Abschnitt 3.3.2 der Vorlage)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="82" />
        <source>Add Drop</source>
        <translation>Tropfen hinzufügen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="56" />
        <source>The tears of the template view's head</source>
        <translation>Die Tränen des Kopfes in der Vorlagenansicht</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="95" />
        <source>Start From Selection</source>
        <translation>Start aus Auswahl</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="96" />
        <source>Move the tear's start to the first selected vertex (its path is traced down from there)</source>
        <translation>Den Start der Träne auf den ersten ausgewählten Vertex setzen (ihr Pfad wird von dort abwärts verfolgt)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="97" />
        <source>Path From Selection</source>
        <translation>Pfad aus Auswahl</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="98" />
        <source>The selected vertices (select, brush or lasso) become the shedding tear's painted path</source>
        <translation>Die ausgewählten Vertices (Auswahl, Pinsel oder Lasso) werden der gemalte Pfad der laufenden Träne</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="99" />
        <source>Trace Path</source>
        <translation>Pfad verfolgen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="100" />
        <source>Trace the path down the face from the start again (steepest descent)</source>
        <translation>Den Pfad vom Start wieder das Gesicht hinab verfolgen (steilster Abstieg)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="101" />
        <source>Remove</source>
        <translation>Entfernen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="102" />
        <source>Remove the tear</source>
        <translation>Die Träne entfernen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="114" />
        <source>Shedding tear</source>
        <translation>Laufende Träne</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="116" />
        <source>How far the path may run down, as a share of the head's height</source>
        <translation>Wie weit der Pfad hinablaufen darf, als Anteil der Kopfhöhe</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="117" />
        <source>Half-width of the path, in hundredths of the head's size</source>
        <translation>Halbe Breite des Pfads, in Hundertsteln der Kopfgröße</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="118" />
        <source>Thickness of the water, in hundredths of the head's size</source>
        <translation>Dicke des Wassers, in Hundertsteln der Kopfgröße</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="121" />
        <source>Share of the top vertices raised at random, then smoothed by moving least squares</source>
        <translation>Anteil der oberen Vertices, die zufällig angehoben und dann mit Moving Least Squares geglättet werden</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="124" />
        <source>Seed of the roughness: the same seed gives the same tear</source>
        <translation>Startwert der Rauheit: derselbe Startwert ergibt dieselbe Träne</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="126" />
        <source>Path length</source>
        <translation>Pfadlänge</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="127" />
        <source>Width (%)</source>
        <translation>Breite (%)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="128" />
        <source>Thickness (%)</source>
        <translation>Dicke (%)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="131" />
        <source>Roughness (%)</source>
        <translation>Rauheit (%)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="132" />
        <source>Seed</source>
        <translation>Startwert</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="139" />
        <source>Drop</source>
        <translation>Tropfen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="83" />
        <source>A drop that leaves the eye, runs down the face and falls from the jaw (seed section 3.3.1)</source>
        <translation>Ein Tropfen, der das Auge verlässt, das Gesicht hinabläuft und vom Kiefer fällt (Abschnitt 3.3.1 der Vorlage)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="144" />
        <source>The drop's unit, in hundredths of the head's size</source>
        <translation>Die Einheit des Tropfens, in Hundertsteln der Kopfgröße</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="145" />
        <source>The drop's time per second of the clip: how fast it stretches and falls</source>
        <translation>Die Zeit des Tropfens je Sekunde des Clips: wie schnell er sich dehnt und fällt</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="149" />
        <source>Size (%)</source>
        <translation>Größe (%)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="119" />
        <source>The share of the path the water covers at the start (the seed's s in h = s + c·t)</source>
        <translation>Der Anteil des Pfades, den das Wasser zu Beginn bedeckt (s in h = s + c·t)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="120" />
        <source>The share of the path the water covers each second (the seed's c in h = s + c·t)</source>
        <translation>Der Anteil des Pfades, den das Wasser je Sekunde bedeckt (c in h = s + c·t)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="129" />
        <source>Covered at start (share)</source>
        <translation>Zu Beginn bedeckt (Anteil)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="130" />
        <source>Speed (share/s)</source>
        <translation>Geschwindigkeit (Anteil/s)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="141" />
        <source>The drop's width (the seed's α)</source>
        <translation>Die Breite des Tropfens (α der Dissertation)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="142" />
        <source>The drop's height (the seed's β)</source>
        <translation>Die Höhe des Tropfens (β der Dissertation)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="143" />
        <source>How fast the drop runs down and falls (the seed's λ)</source>
        <translation>Wie schnell der Tropfen herabläuft und fällt (λ der Dissertation)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="146" />
        <source>Width</source>
        <translation>Breite</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="147" />
        <source>Height</source>
        <translation>Höhe</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="148" />
        <source>Fall speed</source>
        <translation>Fallgeschwindigkeit</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="150" />
        <source>Rate (×)</source>
        <translation>Tempo (×)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="159" />
        <source>A clip of the head the tears stay on as it plays (they join it when baked), or the rest shape</source>
        <translation>Ein Clip des Kopfes, auf dem die Tränen beim Abspielen bleiben (beim Backen kommen sie hinzu), oder die Ruheform</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="160" />
        <source>Follow</source>
        <translation>Folgen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="166" />
        <source>Bake</source>
        <translation>Backen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="168" />
        <source>Bake the timeline's frames into morph targets (the drop's fall on a joint): the project's Tears mesh</source>
        <translation>Die Frames der Zeitleiste in Morph-Targets backen (der Fall des Tropfens auf einem Gelenk): das Tränen-Mesh des Projekts</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="169" />
        <source>Load...</source>
        <translation>Laden...</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="170" />
        <source>Replace the tears with those of a tear file (JSON)</source>
        <translation>Die Tränen durch die einer Tränendatei (JSON) ersetzen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="171" />
        <source>Save...</source>
        <translation>Speichern...</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="172" />
        <source>Write the tears to a file, for mien-cli tears --tears</source>
        <translation>Die Tränen in eine Datei schreiben, für mien-cli tears --tears</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="179" />
        <location filename="../widgets/docks/tears_dock.cpp" line="516" />
        <source>Load tears</source>
        <translation>Tränen laden</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="179" />
        <location filename="../widgets/docks/tears_dock.cpp" line="184" />
        <source>Tear files (*.json)</source>
        <translation>Tränendateien (*.json)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="184" />
        <source>Save tears</source>
        <translation>Tränen speichern</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="212" />
        <source>Tears on %1</source>
        <translation>Tränen auf %1</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="267" />
        <location filename="../widgets/docks/tears_dock.cpp" line="507" />
        <source>Open a head first</source>
        <translation>Zuerst einen Kopf öffnen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="283" />
        <source>the selected vertex</source>
        <translation>dem ausgewählten Vertex</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="286" />
        <source>Place the eyelid_lower_%1 landmark (or eye_outer_%1), or select a vertex to start from</source>
        <translation>Setzen Sie das Landmark eyelid_lower_%1 (oder eye_outer_%1) oder wählen Sie einen Start-Vertex</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="302" />
        <source>No tear from %1: %2</source>
        <translation>Keine Träne von %1: %2</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="306" />
        <source>Add shedding tear</source>
        <translation>Laufende Träne hinzufügen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="306" />
        <source>Add drop</source>
        <translation>Tropfen hinzufügen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="308" />
        <source>%1 starts at %2</source>
        <translation>%1 beginnt bei %2</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="317" />
        <source>Remove tear</source>
        <translation>Träne entfernen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="325" />
        <source>Select a tear and a vertex of the template view's head</source>
        <translation>Wählen Sie eine Träne und einen Vertex des Kopfes in der Vorlagenansicht</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="330" />
        <source>Move tear start</source>
        <translation>Tränenstart verschieben</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="341" />
        <source>Select a shedding tear first (a drop falls; it has no path)</source>
        <translation>Wählen Sie zuerst eine laufende Träne (ein Tropfen fällt; er hat keinen Pfad)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="345" />
        <source>Paint the path first: select at least 3 vertices of the head (brush or lasso)</source>
        <translation>Malen Sie zuerst den Pfad: wählen Sie mindestens 3 Vertices des Kopfes (Pinsel oder Lasso)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="357" />
        <source>Not a path: %1</source>
        <translation>Kein Pfad: %1</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="361" />
        <source>Paint tear path</source>
        <translation>Tränenpfad malen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="371" />
        <source>Trace tear path</source>
        <translation>Tränenpfad verfolgen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="417" />
        <source>Edit tear: %1</source>
        <translation>Träne bearbeiten: %1</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="428" />
        <source>%1: %2 from vertex %3%4</source>
        <translation>%1: %2 ab Vertex %3%4</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="429" />
        <source>shedding</source>
        <translation>laufend</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="429" />
        <source>drop</source>
        <translation>Tropfen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="431" />
        <source>, painted path</source>
        <translation>, gemalter Pfad</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="440" />
        <source>Rest shape (a clip of their own)</source>
        <translation>Ruheform (ein eigener Clip)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="449" />
        <source>The saved tears do not fit the template view's mesh</source>
        <translation>Die gespeicherten Tränen passen nicht zum Mesh der Vorlagenansicht</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="450" />
        <source>No tears: choose an eye, then Add Shedding Tear or Add Drop</source>
        <translation>Keine Tränen: wählen Sie ein Auge, dann Laufende Träne hinzufügen oder Tropfen hinzufügen</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/docks/tears_dock.cpp" line="455" />
        <source>%n tear(s)</source>
        <translation><numerusform>%n Träne</numerusform><numerusform>%n Tränen</numerusform></translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="489" />
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="532" />
        <source>Wrote %1</source>
        <translation>%1 geschrieben</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="586" />
        <source>Add a tear first</source>
        <translation>Fügen Sie zuerst eine Träne hinzu</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="596" />
        <source>Baking tears</source>
        <translation>Tränen werden gebacken</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="600" />
        <source>Baked %1 frames of tears</source>
        <translation>%1 Frames Tränen gebacken</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="601" />
        <source>Bake tears: %1 frames</source>
        <translation>Tränen backen: %1 Frames</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="601" />
        <source>Baked %1 frames. Export the mesh Tears.</source>
        <translation>%1 Frames gebacken. Exportieren Sie das Mesh Tränen.</translation>
    </message>
</context>
<context>
    <name>mien::widgets::TimelineDock</name>
    <message>
        <location filename="../widgets/docks/timeline_dock.cpp" line="17" />
        <source>Timeline</source>
        <translation>Zeitleiste</translation>
    </message>
    <message>
        <location filename="../widgets/docks/timeline_dock.cpp" line="34" />
        <source>To the start</source>
        <translation>Zum Anfang</translation>
    </message>
    <message>
        <location filename="../widgets/docks/timeline_dock.cpp" line="35" />
        <source>A frame back</source>
        <translation>Ein Frame zurück</translation>
    </message>
    <message>
        <location filename="../widgets/docks/timeline_dock.cpp" line="36" />
        <source>Play or pause</source>
        <translation>Abspielen oder anhalten</translation>
    </message>
    <message>
        <location filename="../widgets/docks/timeline_dock.cpp" line="38" />
        <source>A frame on</source>
        <translation>Ein Frame weiter</translation>
    </message>
    <message>
        <location filename="../widgets/docks/timeline_dock.cpp" line="40" />
        <source>Scrub through the clip</source>
        <translation>Durch den Clip fahren</translation>
    </message>
    <message>
        <location filename="../widgets/docks/timeline_dock.cpp" line="46" />
        <source>The frame shown</source>
        <translation>Der gezeigte Frame</translation>
    </message>
    <message>
        <location filename="../widgets/docks/timeline_dock.cpp" line="49" />
        <source>of</source>
        <translation>von</translation>
    </message>
    <message>
        <location filename="../widgets/docks/timeline_dock.cpp" line="52" />
        <source>The clip's length in frames</source>
        <translation>Die Länge des Clips in Frames</translation>
    </message>
    <message>
        <location filename="../widgets/docks/timeline_dock.cpp" line="58" />
        <source> fps</source>
        <translation> fps</translation>
    </message>
    <message>
        <location filename="../widgets/docks/timeline_dock.cpp" line="59" />
        <source>Frames per second</source>
        <translation>Bilder pro Sekunde</translation>
    </message>
    <message>
        <location filename="../widgets/docks/timeline_dock.cpp" line="62" />
        <source>Loop</source>
        <translation>Schleife</translation>
    </message>
    <message>
        <location filename="../widgets/docks/timeline_dock.cpp" line="63" />
        <source>Start over at the end of the clip</source>
        <translation>Am Ende des Clips von vorn beginnen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/timeline_dock.cpp" line="100" />
        <source>Nothing to play</source>
        <translation>Nichts abzuspielen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/timeline_dock.cpp" line="108" />
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
</context>
<context>
    <name>mien::widgets::TransferDock</name>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="454" />
        <source>Transfer</source>
        <translation>Übertragung</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="460" />
        <source>Deformation transfer</source>
        <translation>Deformationsübertragung</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="460" />
        <source>Offsets</source>
        <translation>Versätze</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="461" />
        <source>Offsets: the template's vertex offsets, turned and scaled locally (the seed's delta method). Deformation transfer: its triangles' deformations</source>
        <translation>Versätze: die Punktversätze der Vorlage, örtlich gedreht und skaliert (die Delta-Methode der Dissertation). Deformationsübertragung: die Verformungen ihrer Dreiecke</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="463" />
        <source>Method</source>
        <translation>Verfahren</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="465" />
        <source>Transfer All Expressions</source>
        <translation>Alle Ausdrücke übertragen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="466" />
        <source>Copy every blend shape of the template onto the target as the project's result mesh</source>
        <translation>Alle Blendshapes der Vorlage als Ergebnisnetz des Projekts auf das Ziel kopieren</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="469" />
        <source>The expressions; the weight previews the selected one on both views</source>
        <translation>Die Ausdrücke; das Gewicht zeigt den gewählten in beiden Ansichten</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="474" />
        <source>Weight of the selected expression on the template and the result</source>
        <translation>Gewicht des gewählten Ausdrucks auf Vorlage und Ergebnis</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="475" />
        <location filename="../widgets/docks/transfer_docks.cpp" line="562" />
        <source>Play</source>
        <translation>Abspielen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="478" />
        <source>Play the selected expression, neutral to full and back in 2 s, on the Timeline (Space there); Stop returns to the slider's weight</source>
        <translation>Den gewählten Ausdruck auf der Zeitleiste abspielen, neutral bis voll und zurück in 2 s (dort Leertaste); Stopp kehrt zum Gewicht des Schiebers zurück</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="488" />
        <source>Colour by motion</source>
        <translation>Nach Bewegung einfärben</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="489" />
        <source>Colour both meshes by how far each vertex moves in the selected expression</source>
        <translation>Beide Netze danach einfärben, wie weit sich jeder Punkt im gewählten Ausdruck bewegt</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="491" />
        <source>Colour the template by the self-check</source>
        <translation>Die Vorlage nach der Selbstprüfung einfärben</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="493" />
        <source>Colour the template by how far the target's result, read back onto the fitted template, differs from the fitted template's own (% of the head's size): where the read-out lost motion</source>
        <translation>Die Vorlage danach einfärben, wie weit das Ergebnis des Ziels, auf die angepasste Vorlage zurückgelesen, von dem der angepassten Vorlage abweicht (% der Kopfgröße): wo das Auslesen Bewegung verlor</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="498" />
        <source>The self-check of the selected expression: no ground truth needed</source>
        <translation>Die Selbstprüfung des gewählten Ausdrucks: ohne Referenz</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="507" />
        <location filename="../widgets/docks/transfer_docks.cpp" line="551" />
        <source>Transfer: %1</source>
        <translation>Übertragung: %1</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="542" />
        <source>Nothing to play: the template has no expressions</source>
        <translation>Nichts abzuspielen: die Vorlage hat keine Ausdrücke</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="549" />
        <source>Stop</source>
        <translation>Stopp</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="587" />
        <source>Result: %1 expressions on the target (export it with File &gt; Export, mesh Result)</source>
        <translation>Ergebnis: %1 Ausdrücke auf dem Ziel (Export über Datei &gt; Exportieren, Netz Ergebnis)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="589" />
        <source>Fit first, then transfer the expressions</source>
        <translation>Zuerst anpassen, dann die Ausdrücke übertragen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="595" />
        <source>The fit is missing or stale: Fit in the Fit panel first</source>
        <translation>Die Anpassung fehlt oder ist veraltet: zuerst im Bereich Anpassung anpassen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="604" />
        <source>The template has no expressions (blend shapes) to transfer: add some in the Expressions panel, or import a template that has them</source>
        <translation>Die Vorlage hat keine Ausdrücke (Blendshapes) zum Übertragen: im Bereich Ausdrücke welche hinzufügen oder eine Vorlage mit Ausdrücken importieren</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="611" />
        <source>Transferring</source>
        <translation>Übertrage</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="624" />
        <source>Transferred %1 expressions</source>
        <translation>%1 Ausdrücke übertragen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="628" />
        <source>Transfer %1 expressions</source>
        <translation>%1 Ausdrücke übertragen</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="643" />
        <source>Self-check: read back from the target, the result differs from the fitted template's by %1 % (eyes), %2 % (mouth), %3 % (rest) of the head's size on average, %4 % at most.</source>
        <translation>Selbstprüfung: vom Ziel zurückgelesen weicht das Ergebnis von dem der angepassten Vorlage im Mittel um %1 % (Augen), %2 % (Mund), %3 % (Rest) der Kopfgröße ab, höchstens um %4 %.</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="650" />
        <source>Eyes open to %1 % and %2 % of the neutral (fitted template: %3 % and %4 %).</source>
        <translation>Die Augen öffnen sich zu %1 % und %2 % des neutralen Zustands (angepasste Vorlage: %3 % und %4 %).</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="655" />
        <source>The lips pass through each other at %1 points.</source>
        <translation>Die Lippen durchdringen einander an %1 Punkten.</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="671" />
        <source>%1: self-check, % of the head's size</source>
        <translation>%1: Selbstprüfung, % der Kopfgröße</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="673" />
        <location filename="../widgets/docks/transfer_docks.cpp" line="686" />
        <source>%1: motion</source>
        <translation>%1: Bewegung</translation>
    </message>
</context>
<context>
    <name>mien::widgets::Viewport</name>
    <message>
        <location filename="../widgets/viewport/viewport.cpp" line="43" />
        <source>Orbit: Alt+left drag or middle drag. Pan: Alt+middle or Shift+middle drag. Zoom: wheel or Alt+right drag. F frames the scene.</source>
        <translation>Drehen: Alt+links oder Mitte ziehen. Verschieben: Alt+Mitte oder Umschalt+Mitte ziehen. Zoomen: Mausrad oder Alt+rechts ziehen. F passt die Szene ein.</translation>
    </message>
</context>
</TS>