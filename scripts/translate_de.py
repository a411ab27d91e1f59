#!/usr/bin/env python3
"""Fills translations/mien_de.ts with the German texts below (run after `ninja mien_widgets_lupdate`
adds new source strings). Strings without an entry stay unfinished and show in English."""
import os
import sys
import xml.etree.ElementTree as ET

GERMAN = {
    "Every change to the project; click a step to go back to it": "Jede Änderung am Projekt; ein Klick auf einen Schritt kehrt zu ihm zurück",
    "Main": "Haupt",
    "Open mesh, scene or project": "Netz, Szene oder Projekt öffnen",
    "Meshes, scenes and projects": "Netze, Szenen und Projekte",
    "Open a head mesh or scene (OBJ, glTF, FBX, DAE, PLY, STL, OFF) or a Mien project": "Ein Kopfnetz oder eine Szene (OBJ, glTF, FBX, DAE, PLY, STL, OFF) oder ein Mien-Projekt öffnen",
    "&Save Project": "Projekt &speichern",
    "Save the project (.mien): meshes by reference, landmarks and options": "Das Projekt speichern (.mien): Netze als Verweis, Landmarken und Einstellungen",
    "Save Project &As...": "Projekt speichern &unter...",
    "Save project": "Projekt speichern",
    "Mien projects (*.mien)": "Mien-Projekte (*.mien)",
    "&Edit": "&Bearbeiten",
    "&Undo": "&Rückgängig",
    "&Redo": "&Wiederholen",
    "Clear &Selection": "Auswahl &aufheben",
    "Clear selection": "Auswahl aufheben",
    "&Panels": "&Bedienfelder",
    "&Reset Layout": "Anordnung &zurücksetzen",
    "Nothing selected": "Nichts ausgewählt",
    "Vertex %1 selected": "Punkt %1 ausgewählt",
    "%1 vertices selected": "%1 Punkte ausgewählt",
    "Untitled": "Unbenannt",
    "%1%2 - Mien": "%1%2 - Mien",
    "The project has unsaved changes. Discard them?": "Das Projekt hat ungesicherte Änderungen. Verwerfen?",
    "Showing the sample head": "Zeige den Beispielkopf",
    "Opening project": "Öffne Projekt",
    "Opened %1": "%1 geöffnet",
    "Open %1": "%1 öffnen",
    "Saving": "Speichere",
    "Saved %1": "%1 gespeichert",
    "Scene": "Szene",
    "Item": "Element",
    "Details": "Details",
    "Meshes of the project by role, with their parts, blend shapes, bones and animations": "Die Netze des Projekts nach Rolle, mit ihren Teilen, Blendshapes, Knochen und Animationen",
    "embedded": "eingebettet",
    "%1 vertices, %2 faces": "%1 Punkte, %2 Flächen",
    "Blend shapes": "Blendshapes",
    "Bones": "Knochen",
    "Animation %1": "Animation %1",
    "%1 s": "%1 s",
    "Select vertex %1": "Punkt %1 auswählen",
    "<start>": "<Anfang>",
    "Undo History": "Verlauf",
    "Restoring": "Stelle wieder her",
    "Facial rigging and expression retargeting workstation": "Arbeitsplatz für Gesichts-Rigging und die Übertragung von Ausdrücken",
    "Mesh or scene file to open": "Zu öffnende Netz- oder Szenendatei",
    "Open the built-in sample head": "Den eingebauten Beispielkopf öffnen",
    "Save a picture of the window once the scene is shown, then quit": "Ein Bild des Fensters speichern, sobald die Szene gezeigt ist, dann beenden",
    "Start with the wireframe overlay": "Mit dem Drahtgitter beginnen",
    "Draw N orbiting frames at rest and N while navigating, print both mean frame times, then quit":
        "N kreisende Bilder in Ruhe und N beim Navigieren zeichnen, beide mittleren Bildzeiten ausgeben, dann beenden",
    "Mesh, scene or project file to open": "Zu öffnende Netz-, Szenen- oder Projektdatei",
    "Window size, e.g. 1600x1000": "Fenstergröße, z. B. 1600x1000",
    "Mien did not close cleanly last time. Restore the unsaved work?": "Mien wurde zuletzt nicht sauber beendet. Die ungesicherte Arbeit wiederherstellen?",
    "&X-Ray": "&Röntgenansicht",
    "See through surfaces to what lies behind them": "Durch Oberflächen auf das Dahinterliegende sehen",
    "&Normals": "&Normalen",
    "&Colour By": "&Einfärben nach",
    "Colour the surface by a per-vertex quantity, with a legend": "Die Oberfläche nach einer Größe je Punkt einfärben, mit Legende",
    "Nothing": "Nichts",
    "Blend Shape %1": "Blendshape %1",
    "%1: offset": "%1: Versatz",
    "Open &Recent": "&Zuletzt geöffnet",
    "Restored the unsaved work": "Ungesicherte Arbeit wiederhergestellt",
    "Restore unsaved work": "Ungesicherte Arbeit wiederherstellen",
    "restored work": "wiederhergestellte Arbeit",
    "Mien": "Mien",
    "Cancel": "Abbrechen",
    "Stop the running job; the project stays as it was": "Laufenden Auftrag anhalten; das Projekt bleibt unverändert",
    "Cancelled": "Abgebrochen",
    "&File": "&Datei",
    "&Open...": "Ö&ffnen...",
    "Open mesh or scene": "Netz oder Szene öffnen",
    "Meshes and scenes": "Netze und Szenen",
    "Import a head mesh or scene (OBJ, glTF, FBX, DAE, PLY, STL, OFF)": "Kopfnetz oder Szene importieren (OBJ, glTF, FBX, DAE, PLY, STL, OFF)",
    "Open &Sample Head": "&Beispielkopf öffnen",
    "Show the built-in procedural sample head": "Den eingebauten prozeduralen Beispielkopf zeigen",
    "&Export...": "&Exportieren...",
    "Ctrl+E": "Ctrl+E",
    "Write the scene as glTF/GLB, FBX, OBJ, PLY, STL or DAE": "Die Szene als glTF/GLB, FBX, OBJ, PLY, STL oder DAE schreiben",
    "&Quit": "&Beenden",
    "&View": "&Ansicht",
    "&Frame All": "&Alles einpassen",
    "&Frame Selected": "Auswahl &einpassen",
    "Frame the selection, or everything when nothing is selected": "Die Auswahl einpassen, oder alles, wenn nichts ausgewählt ist",
    "&Wireframe on Shaded": "&Drahtgitter über Schattierung",
    "&Orthographic": "&Orthografisch",
    "Front View": "Vorderansicht",
    "Side View": "Seitenansicht",
    "Top View": "Draufsicht",
    "&Help": "&Hilfe",
    "&About Mien": "Ü&ber Mien",
    "About Mien": "Über Mien",
    "Mien: facial rigging and expression retargeting.\nNavigation: Alt+left or middle drag orbits, Alt+middle or Shift+middle pans, the wheel or Alt+right zooms, F frames.":
        "Mien: Gesichts-Rigging und Übertragung von Ausdrücken.\nNavigation: Alt+links oder mittlere Maustaste ziehen dreht, Alt+Mitte oder Umschalt+Mitte verschiebt, das Mausrad oder Alt+rechts zoomt, F passt ein.",
    "%1 meshes, %2 vertices, %3 faces": "%1 Netze, %2 Punkte, %3 Flächen",
    "Mien - %1": "Mien - %1",
    "Showing %1": "Zeige %1",
    "Another job is running": "Ein anderer Auftrag läuft",
    "Building sample": "Beispiel wird erzeugt",
    "sample head": "Beispielkopf",
    "Importing": "Importiere",
    "Nothing to export": "Nichts zu exportieren",
    "Export scene": "Szene exportieren",
    "Scene files": "Szenendateien",
    "Exporting": "Exportiere",
    "Exported %1": "%1 exportiert",
    "Exported %1 (%2)": "%1 exportiert (%2)",
    "Orbit: Alt+left drag or middle drag. Pan: Alt+middle or Shift+middle drag. Zoom: wheel or Alt+right drag. F frames the scene.":
        "Drehen: Alt+links oder Mitte ziehen. Verschieben: Alt+Mitte oder Umschalt+Mitte ziehen. Zoomen: Mausrad oder Alt+rechts ziehen. F passt die Szene ein.",
}

path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "translations", "mien_de.ts")
tree = ET.parse(path)
missing = 0
for msg in tree.iter("message"):
    src = msg.find("source").text or ""
    tr = msg.find("translation")
    if src in GERMAN:
        tr.text = GERMAN[src]
        tr.attrib.pop("type", None)
    else:
        missing += 1
        print("untranslated: %r" % src, file=sys.stderr)
tree.write(path, encoding="utf-8", xml_declaration=True)
print("mien_de.ts: %d untranslated" % missing)
