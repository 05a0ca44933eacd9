<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>unbolt::app::Cli</name>
    <message>
        <source>--deflection takes a length &gt; 0 in model units or a percentage of the part's size (0.2%), not "%1"</source>
        <translation>--deflection erwartet eine Länge &gt; 0 in Modelleinheiten oder einen Prozentsatz der Bauteilgröße (0.2%), nicht „%1“</translation>
    </message>
    <message>
        <source>--angular-deflection takes an angle in degrees between 0 and 90, not "%1"</source>
        <translation>--angular-deflection erwartet einen Winkel in Grad zwischen 0 und 90, nicht „%1“</translation>
    </message>
    <message>
        <source>info: %1</source>
        <translation>info: %1</translation>
    </message>
    <message>
        <source>--ldraw-library needs a folder</source>
        <translation>--ldraw-library braucht einen Ordner</translation>
    </message>
    <message>
        <source>Official steps:         %1 steps over %2 parts; the planned assembly order agrees on %3 % of the %4 part pairs from different steps it orders (τ = %5, %6 pairs tied)
</source>
        <translation>Offizielle Schritte:    %1 Schritte über %2 Bauteile; die geplante Montagereihenfolge stimmt bei %3 % der %4 Bauteilpaare aus verschiedenen Schritten überein, die sie ordnet (τ = %5, %6 Paare gleichauf)
</translation>
    </message>
    <message>
        <source>Open parts:             %1
</source>
        <translation>Offene Bauteile:        %1
</translation>
    </message>
</context>
<context>
    <name>unbolt::app::Language</name>
    <message>
        <source>System default</source>
        <translation>Systemstandard</translation>
    </message>
</context>
<context>
    <name>unbolt::app::MainWindow</name>
    <message>
        <source>Ready</source>
        <translation>Bereit</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>&amp;Import Model…</source>
        <translation>Modell &amp;importieren…</translation>
    </message>
    <message>
        <source>Ctrl+I</source>
        <translation>Ctrl+I</translation>
    </message>
    <message>
        <source>Import a CAD model (glTF, STEP, OBJ, STL, LDraw, …)</source>
        <translation>Ein CAD-Modell importieren (glTF, STEP, OBJ, STL, LDraw, …)</translation>
    </message>
    <message>
        <source>&amp;Open Project…</source>
        <translation>Projekt ö&amp;ffnen…</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Speichern</translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation>Speichern &amp;unter…</translation>
    </message>
    <message>
        <source>&amp;Close Project</source>
        <translation>Projekt schl&amp;ießen</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <source>&amp;Delete</source>
        <translation>&amp;Löschen</translation>
    </message>
    <message>
        <source>Delete the selected constraints, or collapse the selected partitions</source>
        <translation>Die gewählten Randbedingungen löschen oder die gewählten Baugruppen auflösen</translation>
    </message>
    <message>
        <source>Select &amp;All Parts</source>
        <translation>&amp;Alle Bauteile auswählen</translation>
    </message>
    <message>
        <source>Select &amp;None</source>
        <translation>Auswahl auf&amp;heben</translation>
    </message>
    <message>
        <source>&amp;Find Part…</source>
        <translation>Bauteil &amp;suchen…</translation>
    </message>
    <message>
        <source>Pre&amp;ferences…</source>
        <translation>&amp;Einstellungen…</translation>
    </message>
    <message>
        <source>Choose the editor's language</source>
        <translation>Die Sprache des Editors wählen</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <source>&amp;Undo %1</source>
        <translation>&amp;Rückgängig: %1</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Wiederholen</translation>
    </message>
    <message>
        <source>&amp;Redo %1</source>
        <translation>&amp;Wiederholen: %1</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>Zoom &amp;In</source>
        <translation>Ver&amp;größern</translation>
    </message>
    <message>
        <source>Zoom &amp;Out</source>
        <translation>Ver&amp;kleinern</translation>
    </message>
    <message>
        <source>&amp;Plan</source>
        <translation>&amp;Planung</translation>
    </message>
    <message>
        <source>&amp;Preprocess…</source>
        <translation>&amp;Vorverarbeiten…</translation>
    </message>
    <message>
        <source>Compute the blocking data the planner needs</source>
        <translation>Die Blockierungsdaten berechnen, die der Planer braucht</translation>
    </message>
    <message>
        <source>Allow &amp;Dual Motions</source>
        <translation>&amp;Zweiteilige Bewegungen zulassen</translation>
    </message>
    <message>
        <source>Let parts leave by two-segment paths when no straight motion is free</source>
        <translation>Bauteile auf Pfaden aus zwei Abschnitten entnehmen, wenn keine gerade Bewegung frei ist</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>&amp;About Unbolt</source>
        <translation>Ü&amp;ber Unbolt</translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation>Über &amp;Qt</translation>
    </message>
    <message>
        <source>Main</source>
        <translation>Haupt</translation>
    </message>
    <message>
        <source>No recent files</source>
        <translation>Keine zuletzt geöffneten Dateien</translation>
    </message>
    <message>
        <source>&amp;Clear Menu</source>
        <translation>Menü &amp;leeren</translation>
    </message>
    <message>
        <source>File Not Found</source>
        <translation>Datei nicht gefunden</translation>
    </message>
    <message>
        <source>%1 no longer exists. It has been removed from the recent files.</source>
        <translation>%1 existiert nicht mehr und wurde aus den zuletzt geöffneten Dateien entfernt.</translation>
    </message>
    <message>
        <source>About Unbolt</source>
        <translation>Über Unbolt</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Unbolt %1&lt;/h3&gt;&lt;p&gt;Interactive disassembly planning for CAD assemblies.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Unbolt %1&lt;/h3&gt;&lt;p&gt;Interaktive Demontageplanung für CAD-Baugruppen.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>View</source>
        <translation>Ansicht</translation>
    </message>
    <message>
        <source>&amp;Standard Views</source>
        <translation>&amp;Standardansichten</translation>
    </message>
    <message>
        <source>&amp;Panels</source>
        <translation>&amp;Bereiche</translation>
    </message>
    <message>
        <source>&lt;original&gt;</source>
        <translation>&lt;Ursprung&gt;</translation>
    </message>
    <message>
        <source>Parts</source>
        <translation>Bauteile</translation>
    </message>
    <message>
        <source>Constraints</source>
        <translation>Randbedingungen</translation>
    </message>
    <message>
        <source>Steps</source>
        <translation>Schritte</translation>
    </message>
    <message>
        <source>Diagnostics</source>
        <translation>Diagnose</translation>
    </message>
    <message>
        <source>Statistics</source>
        <translation>Statistik</translation>
    </message>
    <message>
        <source>Undo History</source>
        <translation>Verlauf</translation>
    </message>
    <message>
        <source>Import Model</source>
        <translation>Modell importieren</translation>
    </message>
    <message>
        <source>3D models (%1);;All files (*)</source>
        <translation>3D-Modelle (%1);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Importing %1…</source>
        <translation>%1 wird importiert…</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Import</source>
        <translation>Import</translation>
    </message>
    <message>
        <source>Import Failed</source>
        <translation>Import fehlgeschlagen</translation>
    </message>
    <message>
        <source>Import cancelled</source>
        <translation>Import abgebrochen</translation>
    </message>
    <message>
        <source>Import failed</source>
        <translation>Import fehlgeschlagen</translation>
    </message>
    <message numerus="yes">
        <source>Imported %n part(s)</source>
        <translation>
            <numerusform>%n Bauteil importiert</numerusform>
            <numerusform>%n Bauteile importiert</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>, %n dropped</source>
        <translation>
            <numerusform>, %n verworfen</numerusform>
            <numerusform>, %n verworfen</numerusform>
        </translation>
    </message>
    <message>
        <source>Preprocessing Failed</source>
        <translation>Vorverarbeitung fehlgeschlagen</translation>
    </message>
    <message>
        <source>Preprocessing cancelled</source>
        <translation>Vorverarbeitung abgebrochen</translation>
    </message>
    <message>
        <source>Preprocessing failed</source>
        <translation>Vorverarbeitung fehlgeschlagen</translation>
    </message>
    <message>
        <source>Preprocessed in %1 s</source>
        <translation>Vorverarbeitet in %1 s</translation>
    </message>
    <message>
        <source>Preprocess</source>
        <translation>Vorverarbeiten</translation>
    </message>
    <message>
        <source>The blocking data is computed once per model; planning then takes milliseconds.</source>
        <translation>Die Blockierungsdaten werden einmal je Modell berechnet; die Planung dauert danach Millisekunden.</translation>
    </message>
    <message>
        <source>off</source>
        <translation>aus</translation>
    </message>
    <message>
        <source>Broad resolution (6 × r × r):</source>
        <translation>Grobe Auflösung (6 × r × r):</translation>
    </message>
    <message>
        <source>Dense cone resolution (odd):</source>
        <translation>Feine Kegelauflösung (ungerade):</translation>
    </message>
    <message>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <source>Cone half-angle α:</source>
        <translation>Kegel-Halbwinkel α:</translation>
    </message>
    <message>
        <source>Dual midpoints N:</source>
        <translation>Zwischenpunkte N (zweiteilig):</translation>
    </message>
    <message>
        <source>Planning…</source>
        <translation>Planung läuft…</translation>
    </message>
    <message>
        <source>Plan failed: %1</source>
        <translation>Planung fehlgeschlagen: %1</translation>
    </message>
    <message numerus="yes">
        <source>Plan: %n step(s) in %1 ms</source>
        <translation>
            <numerusform>Plan: %n Schritt in %1 ms</numerusform>
            <numerusform>Plan: %n Schritte in %1 ms</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>, %n stuck</source>
        <translation>
            <numerusform>, %n blockiert</numerusform>
            <numerusform>, %n blockiert</numerusform>
        </translation>
    </message>
    <message>
        <source>Not preprocessed</source>
        <translation>Nicht vorverarbeitet</translation>
    </message>
    <message numerus="yes">
        <source>%n part(s) selected</source>
        <translation>
            <numerusform>%n Bauteil ausgewählt</numerusform>
            <numerusform>%n Bauteile ausgewählt</numerusform>
        </translation>
    </message>
    <message>
        <source>Unbolt[*]</source>
        <translation>Unbolt[*]</translation>
    </message>
    <message>
        <source>%1[*] – Unbolt</source>
        <translation>%1[*] – Unbolt</translation>
    </message>
    <message>
        <source>Open Project</source>
        <translation>Projekt öffnen</translation>
    </message>
    <message>
        <source>Unbolt projects (*.unbolt)</source>
        <translation>Unbolt-Projekte (*.unbolt)</translation>
    </message>
    <message>
        <source>Save Project As</source>
        <translation>Projekt speichern unter</translation>
    </message>
    <message>
        <source>Unsaved Edits</source>
        <translation>Ungespeicherte Änderungen</translation>
    </message>
    <message>
        <source>Save the edits to %1 before closing it?</source>
        <translation>Die Änderungen an %1 vor dem Schließen speichern?</translation>
    </message>
    <message>
        <source>Your edits are lost if you don't save them.</source>
        <translation>Ihre Änderungen gehen verloren, wenn Sie sie nicht speichern.</translation>
    </message>
    <message>
        <source>Project closed</source>
        <translation>Projekt geschlossen</translation>
    </message>
    <message>
        <source>Restore Unsaved Edits</source>
        <translation>Ungespeicherte Änderungen wiederherstellen</translation>
    </message>
    <message>
        <source>&lt;b&gt;Unbolt closed before your last edits to %1 were saved.&lt;/b&gt;</source>
        <translation>&lt;b&gt;Unbolt wurde beendet, bevor Ihre letzten Änderungen an %1 gespeichert waren.&lt;/b&gt;</translation>
    </message>
    <message>
        <source>Restore them to continue where you left off, or discard them and open the file as last saved.</source>
        <translation>Stellen Sie sie wieder her, um dort weiterzumachen, wo Sie aufgehört haben, oder verwerfen Sie sie und öffnen Sie die Datei im zuletzt gespeicherten Stand.</translation>
    </message>
    <message>
        <source>&amp;Restore Edits</source>
        <translation>Änderungen &amp;wiederherstellen</translation>
    </message>
    <message>
        <source>&amp;Discard Edits</source>
        <translation>Änderungen &amp;verwerfen</translation>
    </message>
    <message>
        <source>Restored the unsaved edits of %1</source>
        <translation>Die ungespeicherten Änderungen an %1 wurden wiederhergestellt</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>%1 geöffnet</translation>
    </message>
    <message>
        <source>Cannot Open the Project</source>
        <translation>Das Projekt lässt sich nicht öffnen</translation>
    </message>
    <message>
        <source>Cannot Save the Project</source>
        <translation>Das Projekt lässt sich nicht speichern</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <source>Autosave failed: %1</source>
        <translation>Automatisches Speichern fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>Exploded View</source>
        <translation>Explosionsansicht</translation>
    </message>
    <message>
        <source>Fast-Forward</source>
        <translation>Schnelldurchlauf</translation>
    </message>
    <message>
        <source>Action Diagram</source>
        <translation>Aktionsdiagramm</translation>
    </message>
    <message>
        <source>Step Animation</source>
        <translation>Schrittanimation</translation>
    </message>
    <message>
        <source>Timeline</source>
        <translation>Zeitleiste</translation>
    </message>
    <message>
        <source>&amp;Constraints</source>
        <translation>&amp;Randbedingungen</translation>
    </message>
    <message>
        <source>Removal</source>
        <translation>Ausbau</translation>
    </message>
    <message>
        <source>Path</source>
        <translation>Pfad</translation>
    </message>
    <message>
        <source>Set as &amp;Targets</source>
        <translation>Als &amp;Ziele festlegen</translation>
    </message>
    <message>
        <source>Plan only what it takes to remove the selected parts</source>
        <translation>Nur planen, was zum Ausbau der gewählten Bauteile nötig ist</translation>
    </message>
    <message>
        <source>&amp;Add to Targets</source>
        <translation>Zu den Zielen &amp;hinzufügen</translation>
    </message>
    <message>
        <source>C&amp;lear Targets</source>
        <translation>Ziele &amp;entfernen</translation>
    </message>
    <message>
        <source>Plan a full disassembly</source>
        <translation>Eine vollständige Demontage planen</translation>
    </message>
    <message>
        <source>Set as &amp;Base Part</source>
        <translation>Als &amp;Basisteil festlegen</translation>
    </message>
    <message>
        <source>The selected part never moves</source>
        <translation>Das gewählte Bauteil bewegt sich nie</translation>
    </message>
    <message>
        <source>Clear Base Part</source>
        <translation>Basisteil entfernen</translation>
    </message>
    <message>
        <source>&amp;Fuse Selected</source>
        <translation>Auswahl &amp;verbinden</translation>
    </message>
    <message>
        <source>&amp;Collapse Partition</source>
        <translation>Baugruppe auf&amp;lösen</translation>
    </message>
    <message>
        <source>&amp;Why Can't It Come Out?</source>
        <translation>&amp;Warum geht es nicht heraus?</translation>
    </message>
    <message>
        <source>The selected part's removal motions with their blockers; designate or exclude one</source>
        <translation>Die Ausbaubewegungen des gewählten Bauteils mit ihren Blockierern; eine vorgeben oder ausschließen</translation>
    </message>
    <message>
        <source>Draw &amp;Path…</source>
        <translation>&amp;Pfad zeichnen…</translation>
    </message>
    <message>
        <source>Draw a cascaded removal path for the selected part</source>
        <translation>Einen mehrteiligen Ausbaupfad für das gewählte Bauteil zeichnen</translation>
    </message>
    <message>
        <source>Find &amp;Recurrences</source>
        <translation>&amp;Wiederholungen finden</translation>
    </message>
    <message>
        <source>Highlight every other group of parts that repeats the selection</source>
        <translation>Jede andere Gruppe von Bauteilen hervorheben, die die Auswahl wiederholt</translation>
    </message>
    <message>
        <source>Pro&amp;pagate Last Constraint</source>
        <translation>Letzte Randbedingung über&amp;tragen</translation>
    </message>
    <message>
        <source>Set the last fuse or removal action on every recurrence of the selection</source>
        <translation>Die letzte Verbindung oder Ausbaubewegung auf jede Wiederholung der Auswahl übertragen</translation>
    </message>
    <message>
        <source>&amp;Split Stack…</source>
        <translation>Stapel &amp;teilen…</translation>
    </message>
    <message>
        <source>Select the parts of a constellation first.</source>
        <translation>Wählen Sie zuerst die Bauteile einer Konstellation aus.</translation>
    </message>
    <message numerus="yes">
        <source>%n instance(s) of the selection's constellation, highlighted.</source>
        <translation>
            <numerusform>%n Vorkommen der Konstellation der Auswahl, hervorgehoben.</numerusform>
            <numerusform>%n Vorkommen der Konstellation der Auswahl, hervorgehoben.</numerusform>
        </translation>
    </message>
    <message>
        <source>No recurrences: %1</source>
        <translation>Keine Wiederholungen: %1</translation>
    </message>
    <message>
        <source>Fuse parts or designate a removal action first, then propagate it.</source>
        <translation>Verbinden Sie zuerst Bauteile oder geben Sie eine Ausbaubewegung vor und übertragen Sie sie dann.</translation>
    </message>
    <message>
        <source>Cannot propagate: %1</source>
        <translation>Übertragen nicht möglich: %1</translation>
    </message>
    <message>
        <source>No other recurrence to propagate to.</source>
        <translation>Keine weitere Wiederholung, auf die übertragen werden kann.</translation>
    </message>
    <message numerus="yes">
        <source>Propagated to %n recurrence(s).</source>
        <translation>
            <numerusform>Auf %n Wiederholung übertragen.</numerusform>
            <numerusform>Auf %n Wiederholungen übertragen.</numerusform>
        </translation>
    </message>
    <message>
        <source>&amp;Export</source>
        <translation>&amp;Exportieren</translation>
    </message>
    <message>
        <source>Manual as &amp;PDF…</source>
        <translation>Anleitung als &amp;PDF…</translation>
    </message>
    <message>
        <source>Steps as &amp;SVG…</source>
        <translation>Schritte als &amp;SVG…</translation>
    </message>
    <message>
        <source>Steps as P&amp;NG…</source>
        <translation>Schritte als P&amp;NG…</translation>
    </message>
    <message>
        <source>Animated &amp;glTF…</source>
        <translation>Animiertes &amp;glTF…</translation>
    </message>
    <message>
        <source>Sequence &amp;JSON…</source>
        <translation>Sequenz als &amp;JSON…</translation>
    </message>
    <message>
        <source>&amp;Print…</source>
        <translation>&amp;Drucken…</translation>
    </message>
    <message>
        <source>Print Pre&amp;view…</source>
        <translation>Druck&amp;vorschau…</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>Exportieren</translation>
    </message>
    <message>
        <source>There is no sequence to export yet: plan one first.</source>
        <translation>Es gibt noch keine Sequenz zum Exportieren: Planen Sie zuerst eine.</translation>
    </message>
    <message>
        <source>Export Manual as PDF</source>
        <translation>Anleitung als PDF exportieren</translation>
    </message>
    <message>
        <source>PDF files (*.pdf)</source>
        <translation>PDF-Dateien (*.pdf)</translation>
    </message>
    <message>
        <source>Folder for the Step Pictures</source>
        <translation>Ordner für die Schrittbilder</translation>
    </message>
    <message>
        <source>Export Animated glTF</source>
        <translation>Animiertes glTF exportieren</translation>
    </message>
    <message>
        <source>glTF files (*.glb *.gltf)</source>
        <translation>glTF-Dateien (*.glb *.gltf)</translation>
    </message>
    <message>
        <source>Export Sequence JSON</source>
        <translation>Sequenz-JSON exportieren</translation>
    </message>
    <message>
        <source>JSON files (*.json)</source>
        <translation>JSON-Dateien (*.json)</translation>
    </message>
    <message>
        <source>Writing the manual…</source>
        <translation>Die Anleitung wird geschrieben…</translation>
    </message>
    <message>
        <source>Writing the step pictures…</source>
        <translation>Die Schrittbilder werden geschrieben…</translation>
    </message>
    <message>
        <source>Export cancelled</source>
        <translation>Export abgebrochen</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>%1 exportiert</translation>
    </message>
    <message>
        <source>Printing the manual…</source>
        <translation>Die Anleitung wird gedruckt…</translation>
    </message>
    <message>
        <source>Printing cancelled</source>
        <translation>Drucken abgebrochen</translation>
    </message>
    <message>
        <source>Print Preview</source>
        <translation>Druckvorschau</translation>
    </message>
    <message>
        <source>Re-import Model</source>
        <translation>Modell erneut importieren</translation>
    </message>
    <message>
        <source>&amp;Re-import Model…</source>
        <translation>Modell &amp;erneut importieren…</translation>
    </message>
    <message>
        <source>Import a revised version of the model, keeping constraints and notes of the parts that remain</source>
        <translation>Eine überarbeitete Fassung des Modells importieren; Vorgaben und Notizen der verbleibenden Bauteile bleiben erhalten</translation>
    </message>
    <message>
        <source>Re-import</source>
        <translation>Erneuter Import</translation>
    </message>
    <message>
        <source>Re-imported %1.</source>
        <translation>%1 erneut importiert.</translation>
    </message>
    <message>
        <source>&amp;Web Manual…</source>
        <translation>&amp;Web-Anleitung…</translation>
    </message>
    <message>
        <source>Folder for the Web Manual</source>
        <translation>Ordner für die Web-Anleitung</translation>
    </message>
    <message>
        <source>Writing the web manual…</source>
        <translation>Web-Anleitung wird geschrieben…</translation>
    </message>
    <message>
        <source>Save &amp;View for Step</source>
        <translation>&amp;Ansicht für Schritt speichern</translation>
    </message>
    <message>
        <source>The current step&apos;s pictures show it as the viewport does now</source>
        <translation>Die Bilder des aktuellen Schritts zeigen ihn so, wie die Ansicht ihn jetzt zeigt</translation>
    </message>
    <message>
        <source>Reset Step Vie&amp;w</source>
        <translation>Schrittansicht &amp;zurücksetzen</translation>
    </message>
    <message>
        <source>The current step&apos;s pictures frame its moving parts again</source>
        <translation>Die Bilder des aktuellen Schritts rahmen wieder seine bewegten Bauteile ein</translation>
    </message>
    <message>
        <source>Add &amp;Callout…</source>
        <translation>&amp;Beschriftung hinzufügen…</translation>
    </message>
    <message>
        <source>Label the selected part in the current step&apos;s pictures</source>
        <translation>Das gewählte Bauteil in den Bildern des aktuellen Schritts beschriften</translation>
    </message>
    <message>
        <source>View saved for the step</source>
        <translation>Ansicht für den Schritt gespeichert</translation>
    </message>
    <message>
        <source>Add Callout</source>
        <translation>Beschriftung hinzufügen</translation>
    </message>
    <message>
        <source>Label:</source>
        <translation>Text:</translation>
    </message>
</context>
<context>
    <name>unbolt::app::PreferencesDialog</name>
    <message>
        <source>Preferences</source>
        <translation>Einstellungen</translation>
    </message>
    <message>
        <source>&amp;Language:</source>
        <translation>&amp;Sprache:</translation>
    </message>
    <message>
        <source>The editor switches at once; the choice is kept for the next start.</source>
        <translation>Der Editor wechselt sofort; die Wahl bleibt für den nächsten Start erhalten.</translation>
    </message>
    <message>
        <source>LDraw Library</source>
        <translation>LDraw-Bibliothek</translation>
    </message>
    <message>
        <source>LDraw &amp;library:</source>
        <translation>LDraw-&amp;Bibliothek:</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Durchsuchen…</translation>
    </message>
    <message>
        <source>The folder with parts/ and p/ where LDraw models find the parts they do not embed.</source>
        <translation>Der Ordner mit parts/ und p/, in dem LDraw-Modelle die Bauteile finden, die sie nicht selbst enthalten.</translation>
    </message>
</context>
<context>
    <name>unbolt::app::PreprocessDialog</name>
    <message>
        <source>Preprocessing</source>
        <translation>Vorverarbeitung</translation>
    </message>
    <message>
        <source>&lt;b&gt;Computing the blocking data of %1&lt;/b&gt;</source>
        <translation>&lt;b&gt;Blockierungsdaten von %1 werden berechnet&lt;/b&gt;</translation>
    </message>
    <message>
        <source>Starting…</source>
        <translation>Start…</translation>
    </message>
    <message>
        <source>Estimating the time left…</source>
        <translation>Restzeit wird geschätzt…</translation>
    </message>
    <message>
        <source>Stage: %1</source>
        <translation>Phase: %1</translation>
    </message>
    <message>
        <source>%1 elapsed, about %2 left</source>
        <translation>%1 vergangen, noch etwa %2</translation>
    </message>
    <message>
        <source>%1 elapsed, estimating the time left…</source>
        <translation>%1 vergangen, Restzeit wird geschätzt…</translation>
    </message>
    <message>
        <source>Cancelling…</source>
        <translation>Wird abgebrochen…</translation>
    </message>
</context>
<context>
    <name>unbolt::model::AssemblyImport</name>
    <message>
        <source>the product has no shape (empty product)</source>
        <translation>das Produkt hat keine Form (leeres Produkt)</translation>
    </message>
    <message>
        <source>%1 solid %2</source>
        <translation>%1 Körper %2</translation>
    </message>
    <message>
        <source>%1 surfaces</source>
        <translation>%1 Flächen</translation>
    </message>
    <message>
        <source>unnamed</source>
        <translation>unbenannt</translation>
    </message>
    <message>
        <source>"%1" is nested more than 64 levels deep; its contents were skipped</source>
        <translation>„%1“ ist mehr als 64 Ebenen tief verschachtelt; sein Inhalt wurde übersprungen</translation>
    </message>
    <message>
        <source>the assembly has no components (empty product)</source>
        <translation>die Baugruppe hat keine Komponenten (leeres Produkt)</translation>
    </message>
    <message numerus="yes">
        <source>the %1 file has %n problem(s) the reader could not repair (first: %2); what could be read was imported</source>
        <translation>
            <numerusform>die %1-Datei hat %n Problem, das der Leser nicht beheben konnte (erstes: %2); was lesbar war, wurde importiert</numerusform>
            <numerusform>die %1-Datei hat %n Probleme, die der Leser nicht beheben konnte (erstes: %2); was lesbar war, wurde importiert</numerusform>
        </translation>
    </message>
    <message>
        <source>the file is truncated (it ends without END-ISO-10303-21); the entities before the cut were read</source>
        <translation>die Datei ist abgeschnitten (sie endet ohne END-ISO-10303-21); die Entitäten vor dem Schnitt wurden gelesen</translation>
    </message>
    <message>
        <source>%1: cannot read the file as %2 (it is malformed, truncated or not %2)</source>
        <translation>%1: die Datei kann nicht als %2 gelesen werden (sie ist fehlerhaft, abgeschnitten oder kein %2)</translation>
    </message>
    <message>
        <source>%1: Open CASCADE failed to read the file (%2)</source>
        <translation>%1: Open CASCADE konnte die Datei nicht lesen (%2)</translation>
    </message>
    <message>
        <source>the reader could not transfer every shape of the file; what it could was imported</source>
        <translation>der Leser konnte nicht jede Form der Datei übertragen; was er konnte, wurde importiert</translation>
    </message>
    <message>
        <source>%1: cannot read the file as BREP (%2)</source>
        <translation>%1: die Datei kann nicht als BREP gelesen werden (%2)</translation>
    </message>
    <message>
        <source>%1: cannot read the file as BREP (it is malformed, truncated or not BREP)</source>
        <translation>%1: die Datei kann nicht als BREP gelesen werden (sie ist fehlerhaft, abgeschnitten oder kein BREP)</translation>
    </message>
    <message>
        <source>it is unbounded (an infinite surface), so it cannot be tessellated</source>
        <translation>sie ist unbegrenzt (eine unendliche Fläche) und kann daher nicht trianguliert werden</translation>
    </message>
    <message>
        <source>its bounding box is empty or unbounded, so it cannot be tessellated</source>
        <translation>ihr Begrenzungsquader ist leer oder unbegrenzt, daher kann sie nicht trianguliert werden</translation>
    </message>
    <message numerus="yes">
        <source>none of its %n face(s) could be tessellated</source>
        <translation>
            <numerusform>ihre %n Fläche konnte nicht trianguliert werden</numerusform>
            <numerusform>keine ihrer %n Flächen konnte trianguliert werden</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>"%1": %2 of %n face(s) could not be tessellated and are missing</source>
        <translation>
            <numerusform>„%1“: %2 von %n Fläche konnte nicht trianguliert werden und fehlt</numerusform>
            <numerusform>„%1“: %2 von %n Flächen konnten nicht trianguliert werden und fehlen</numerusform>
        </translation>
    </message>
    <message>
        <source>tessellation failed (%1)</source>
        <translation>Triangulierung fehlgeschlagen (%1)</translation>
    </message>
    <message numerus="yes">
        <source>%n shape(s) of only curves or points (construction geometry) were left out</source>
        <translation>
            <numerusform>%n Form nur aus Kurven oder Punkten (Konstruktionsgeometrie) wurde ausgelassen</numerusform>
            <numerusform>%n Formen nur aus Kurven oder Punkten (Konstruktionsgeometrie) wurden ausgelassen</numerusform>
        </translation>
    </message>
    <message>
        <source>%1: the file contains no shapes</source>
        <translation>%1: die Datei enthält keine Formen</translation>
    </message>
    <message>
        <source>%1: %2 triangles exceed the import limit of %3 (try a larger deflection)</source>
        <translation>%1: %2 Dreiecke überschreiten die Importgrenze von %3 (versuchen Sie eine größere Abweichung)</translation>
    </message>
    <message>
        <source>%1: STEP, IGES and BREP files are read through Open CASCADE, which this build of Unbolt does not have (rebuild with -DUNBOLT_OCCT=ON, or convert the file to glTF)</source>
        <translation>%1: STEP-, IGES- und BREP-Dateien werden mit Open CASCADE gelesen, das diese Unbolt-Version nicht enthält (mit -DUNBOLT_OCCT=ON neu bauen oder die Datei nach glTF umwandeln)</translation>
    </message>
    <message>
        <source>%1: cannot open the file (%2)</source>
        <translation>%1: die Datei lässt sich nicht öffnen (%2)</translation>
    </message>
    <message>
        <source>%1: the file holds no LDraw model</source>
        <translation>%1: die Datei enthält kein LDraw-Modell</translation>
    </message>
    <message>
        <source>sub-model "%1" is nested too deep or contains itself; the repeat was skipped</source>
        <translation>Untermodell „%1“ ist zu tief verschachtelt oder enthält sich selbst; die Wiederholung wurde übersprungen</translation>
    </message>
    <message>
        <source>part file "%1" not found</source>
        <translation>Bauteildatei „%1“ nicht gefunden</translation>
    </message>
    <message>
        <source>its transform is singular (flattened to a plane)</source>
        <translation>seine Transformation ist singulär (auf eine Ebene abgeflacht)</translation>
    </message>
    <message>
        <source>part file "%1" has no faces</source>
        <translation>Bauteildatei „%1“ hat keine Flächen</translation>
    </message>
    <message numerus="yes">
        <source>%n part file(s) not found, their parts were not imported: %1</source>
        <translation>
            <numerusform>%n Bauteildatei nicht gefunden, ihre Bauteile wurden nicht importiert: %1</numerusform>
            <numerusform>%n Bauteildateien nicht gefunden, ihre Bauteile wurden nicht importiert: %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n primitive or sub-part file(s) not found, the parts using them lack that geometry: %1</source>
        <translation>
            <numerusform>%n Primitiv- oder Teilbauteildatei nicht gefunden, den Bauteilen, die sie verwenden, fehlt diese Geometrie: %1</numerusform>
            <numerusform>%n Primitiv- oder Teilbauteildateien nicht gefunden, den Bauteilen, die sie verwenden, fehlt diese Geometrie: %1</numerusform>
        </translation>
    </message>
    <message>
        <source>unknown LDraw colour codes, shown grey: %1</source>
        <translation>unbekannte LDraw-Farbcodes, grau dargestellt: %1</translation>
    </message>
    <message numerus="yes">
        <source>%n face(s) outside any part file were ignored</source>
        <translation>
            <numerusform>%n Fläche außerhalb einer Bauteildatei wurde ignoriert</numerusform>
            <numerusform>%n Flächen außerhalb von Bauteildateien wurden ignoriert</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n open part(s) closed by a volumetric repair</source>
        <translation>
            <numerusform>%n offenes Bauteil volumetrisch repariert und geschlossen</numerusform>
            <numerusform>%n offene Bauteile volumetrisch repariert und geschlossen</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n part(s) with holes too wide to tell inside from outside, closed as a thin skin: %1</source>
        <translation>
            <numerusform>%n Bauteil mit zu großen Löchern, um innen und außen zu unterscheiden, als dünne Haut geschlossen: %1</numerusform>
            <numerusform>%n Bauteile mit zu großen Löchern, um innen und außen zu unterscheiden, als dünne Haut geschlossen: %1</numerusform>
        </translation>
    </message>
    <message>
        <source>this build of Unbolt has no OpenVDB, so open LDraw parts stay open and their blocking is less reliable (rebuild with -DUNBOLT_OPENVDB=ON)</source>
        <translation>diese Unbolt-Version hat kein OpenVDB, daher bleiben offene LDraw-Bauteile offen und ihre Blockierung ist weniger verlässlich (mit -DUNBOLT_OPENVDB=ON neu bauen)</translation>
    </message>
    <message numerus="yes">
        <source>%n open part(s) closed volumetrically for blocking (the shown mesh is unchanged; the closed copy deviates at most %1% of the part's size)</source>
        <translation>
            <numerusform>%n offenes Bauteil für die Blockierung volumetrisch geschlossen (das angezeigte Netz bleibt unverändert; die geschlossene Kopie weicht höchstens %1% der Bauteilgröße ab)</numerusform>
            <numerusform>%n offene Bauteile für die Blockierung volumetrisch geschlossen (das angezeigte Netz bleibt unverändert; die geschlossene Kopie weicht höchstens %1% der Bauteilgröße ab)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n of the closed geometries had holes too wide to tell inside from outside: a skin half a voxel thick around the surface stands for them: %1</source>
        <translation>
            <numerusform>%n der geschlossenen Geometrien hatte zu große Löcher, um innen und außen zu unterscheiden: eine Haut von einem halben Voxel Dicke um die Oberfläche steht für sie: %1</numerusform>
            <numerusform>%n der geschlossenen Geometrien hatten zu große Löcher, um innen und außen zu unterscheiden: eine Haut von einem halben Voxel Dicke um die Oberfläche steht für sie: %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n open geometry(ies) could not be closed within the fidelity bound and stay open for blocking (slower, less reliable): %1</source>
        <translation>
            <numerusform>%n offene Geometrie ließ sich nicht innerhalb der Genauigkeitsgrenze schließen und bleibt für die Blockierung offen (langsamer, weniger verlässlich): %1</numerusform>
            <numerusform>%n offene Geometrien ließen sich nicht innerhalb der Genauigkeitsgrenze schließen und bleiben für die Blockierung offen (langsamer, weniger verlässlich): %1</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>unbolt::model::ConstraintListModel</name>
    <message numerus="yes">
        <source>… (%n parts)</source>
        <translation>
            <numerusform>… (%n Bauteil)</numerusform>
            <numerusform>… (%n Bauteile)</numerusform>
        </translation>
    </message>
    <message>
        <source>Applies to every part</source>
        <translation>Gilt für alle Bauteile</translation>
    </message>
    <message>
        <source>Applies to: %1</source>
        <translation>Gilt für: %1</translation>
    </message>
    <message>
        <source>Fused "%1": %2</source>
        <translation>Verbunden „%1“: %2</translation>
    </message>
    <message numerus="yes">
        <source>path of %n segment(s)</source>
        <translation>
            <numerusform>Pfad aus %n Abschnitt</numerusform>
            <numerusform>Pfad aus %n Abschnitten</numerusform>
        </translation>
    </message>
    <message>
        <source>translation along %1</source>
        <translation>Verschiebung entlang %1</translation>
    </message>
    <message>
        <source>Remove %1 by %2</source>
        <translation>%1 entnehmen durch %2</translation>
    </message>
    <message>
        <source>Never along %1 (± %2°)</source>
        <translation>Nie entlang %1 (± %2°)</translation>
    </message>
    <message>
        <source>Targets: %1</source>
        <translation>Ziele: %1</translation>
    </message>
    <message>
        <source>Base part: %1</source>
        <translation>Basisteil: %1</translation>
    </message>
</context>
<context>
    <name>unbolt::model::PartsTreeModel</name>
    <message>
        <source>Part</source>
        <translation>Bauteil</translation>
    </message>
</context>
<context>
    <name>unbolt::model::SequenceStepModel</name>
    <message>
        <source>%1 × %2</source>
        <translation>%1 × %2</translation>
    </message>
    <message>
        <source>, then </source>
        <translation>, dann </translation>
    </message>
    <message>
        <source>Step</source>
        <translation>Schritt</translation>
    </message>
    <message>
        <source>Parts</source>
        <translation>Bauteile</translation>
    </message>
    <message>
        <source>Motion</source>
        <translation>Bewegung</translation>
    </message>
    <message>
        <source>Title</source>
        <translation>Titel</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>Notizen</translation>
    </message>
    <message numerus="yes">
        <source>%n motion(s)</source>
        <translation>
            <numerusform>%n Bewegung</numerusform>
            <numerusform>%n Bewegungen</numerusform>
        </translation>
    </message>
    <message>
        <source>Tools</source>
        <translation>Werkzeuge</translation>
    </message>
</context>
<context>
    <name>unbolt::views::ActionDiagramPanel</name>
    <message>
        <source>Steps %1–%2 of %3</source>
        <translation>Schritte %1–%2 von %3</translation>
    </message>
    <message>
        <source>&amp;Steps per diagram:</source>
        <translation>&amp;Schritte je Diagramm:</translation>
    </message>
    <message>
        <source>&amp;Animate Steps</source>
        <translation>Schritte &amp;animieren</translation>
    </message>
    <message>
        <source>Shows each step of the diagram moving, one after another</source>
        <translation>Zeigt jeden Schritt des Diagramms in Bewegung, einen nach dem anderen</translation>
    </message>
</context>
<context>
    <name>unbolt::views::ConstraintsPanel</name>
    <message>
        <source>No constraints yet.
Fuse parts in the Parts panel; designated motions, excluded directions, targets and the base part appear here too.</source>
        <translation>Noch keine Randbedingungen.
Verbinden Sie Bauteile im Bereich Bauteile; festgelegte Bewegungen, ausgeschlossene Richtungen, Ziele und das Basisteil erscheinen ebenfalls hier.</translation>
    </message>
    <message>
        <source>Tick to apply, untick to switch off.</source>
        <translation>Anhaken zum Anwenden, abhaken zum Abschalten.</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Löschen</translation>
    </message>
    <message>
        <source>Remove the selected constraints</source>
        <translation>Die gewählten Randbedingungen entfernen</translation>
    </message>
</context>
<context>
    <name>unbolt::views::DiagnosticsPanel</name>
    <message>
        <source>Problem</source>
        <translation>Problem</translation>
    </message>
    <message>
        <source>Details</source>
        <translation>Details</translation>
    </message>
    <message>
        <source>Select</source>
        <translation>Auswählen</translation>
    </message>
    <message>
        <source>Fuse These</source>
        <translation>Verbinden</translation>
    </message>
    <message>
        <source>Fuse the group into one partition: it then moves as one</source>
        <translation>Die Gruppe zu einer Baugruppe verbinden: sie bewegt sich dann als Ganzes</translation>
    </message>
    <message>
        <source>Cannot Fuse</source>
        <translation>Verbinden nicht möglich</translation>
    </message>
    <message>
        <source>Interlocking %1</source>
        <translation>Verhakt %1</translation>
    </message>
    <message>
        <source>No model yet.</source>
        <translation>Noch kein Modell.</translation>
    </message>
    <message>
        <source>Planning failed</source>
        <translation>Planung fehlgeschlagen</translation>
    </message>
    <message>
        <source>The constraints do not fit</source>
        <translation>Die Randbedingungen passen nicht zusammen</translation>
    </message>
    <message>
        <source>Stuck targets</source>
        <translation>Blockierte Ziele</translation>
    </message>
    <message>
        <source>free, but would leave parts floating</source>
        <translation>frei, würde aber Bauteile schwebend zurücklassen</translation>
    </message>
    <message>
        <source>blocked by %1</source>
        <translation>blockiert durch %1</translation>
    </message>
    <message>
        <source>nothing stored</source>
        <translation>nichts gespeichert</translation>
    </message>
    <message>
        <source>Smallest interlocking group</source>
        <translation>Kleinste verhakte Gruppe</translation>
    </message>
    <message>
        <source>no sampled motion separates them</source>
        <translation>keine abgetastete Bewegung trennt sie</translation>
    </message>
    <message>
        <source>they block each other in a cycle</source>
        <translation>sie blockieren sich gegenseitig im Kreis</translation>
    </message>
    <message>
        <source>Overlapping pairs</source>
        <translation>Überlappende Paare</translation>
    </message>
    <message>
        <source>overlap by %1 %2: every direction reads blocked</source>
        <translation>Überlappung um %1 %2: jede Richtung gilt als blockiert</translation>
    </message>
    <message>
        <source>Thin or un-eroded parts</source>
        <translation>Dünne oder nicht erodierte Bauteile</translation>
    </message>
    <message>
        <source>thinner than 2ε = %1 %2</source>
        <translation>dünner als 2ε = %1 %2</translation>
    </message>
    <message>
        <source>Dropped at import</source>
        <translation>Beim Import verworfen</translation>
    </message>
    <message>
        <source>Import warnings</source>
        <translation>Importwarnungen</translation>
    </message>
    <message>
        <source>Planner notes</source>
        <translation>Hinweise des Planers</translation>
    </message>
    <message>
        <source>Nothing found at import.
Preprocess the model to check for overlaps and stuck parts.</source>
        <translation>Beim Import nichts gefunden.
Verarbeiten Sie das Modell vor, um Überlappungen und blockierte Bauteile zu prüfen.</translation>
    </message>
    <message>
        <source>No problems found so far; planning…</source>
        <translation>Bisher keine Probleme; Planung läuft…</translation>
    </message>
    <message>
        <source>No problems: every target can be reached, no parts overlap.</source>
        <translation>Keine Probleme: jedes Ziel ist erreichbar, keine Bauteile überlappen.</translation>
    </message>
</context>
<context>
    <name>unbolt::views::ExplodedViewPanel</name>
    <message>
        <source>Explode</source>
        <translation>Auseinanderziehen</translation>
    </message>
    <message>
        <source>Collapse</source>
        <translation>Zusammensetzen</translation>
    </message>
    <message>
        <source>How far the parts are apart</source>
        <translation>Wie weit die Teile auseinanderliegen</translation>
    </message>
    <message>
        <source>This sequence has %1 steps in %2 directions: an exploded view shows up to %3 steps and %4 directions clearly. Fast-forward shows it over time.</source>
        <translation>Diese Reihenfolge hat %1 Schritte in %2 Richtungen: Eine Explosionsansicht zeigt bis zu %3 Schritte und %4 Richtungen übersichtlich. Der Schnelldurchlauf zeigt sie im zeitlichen Ablauf.</translation>
    </message>
    <message>
        <source>Show Fast-Forward</source>
        <translation>Schnelldurchlauf zeigen</translation>
    </message>
    <message>
        <source>Show Exploded View Anyway</source>
        <translation>Explosionsansicht trotzdem zeigen</translation>
    </message>
</context>
<context>
    <name>unbolt::views::FastForwardPanel</name>
    <message>
        <source>Pause (shows the step's action diagram)</source>
        <translation>Anhalten (zeigt das Aktionsdiagramm des Schritts)</translation>
    </message>
    <message>
        <source>Play</source>
        <translation>Abspielen</translation>
    </message>
    <message>
        <source>%1×</source>
        <translation>%1×</translation>
    </message>
    <message>
        <source>Steps per second</source>
        <translation>Schritte pro Sekunde</translation>
    </message>
    <message>
        <source>Scrub through the sequence</source>
        <translation>Durch die Reihenfolge spulen</translation>
    </message>
</context>
<context>
    <name>unbolt::views::OffscreenView</name>
    <message>
        <source>Could not create an OpenGL 3.3 context.</source>
        <translation>Es ließ sich kein OpenGL-3.3-Kontext anlegen.</translation>
    </message>
    <message>
        <source>OpenGL 3.3 is needed, the driver offers %1.%2.</source>
        <translation>OpenGL 3.3 wird benötigt, der Treiber bietet %1.%2.</translation>
    </message>
</context>
<context>
    <name>unbolt::views::PartsPanel</name>
    <message>
        <source>Cannot Fuse</source>
        <translation>Verbinden nicht möglich</translation>
    </message>
    <message>
        <source>Group %1</source>
        <translation>Gruppe %1</translation>
    </message>
    <message>
        <source>Search parts by name</source>
        <translation>Bauteile nach Namen suchen</translation>
    </message>
    <message>
        <source>&amp;Fuse Selected</source>
        <translation>Auswahl &amp;verbinden</translation>
    </message>
    <message>
        <source>&amp;Collapse Partition</source>
        <translation>Baugruppe &amp;auflösen</translation>
    </message>
    <message>
        <source>&amp;Rename</source>
        <translation>&amp;Umbenennen</translation>
    </message>
    <message>
        <source>&amp;Hide</source>
        <translation>Aus&amp;blenden</translation>
    </message>
    <message>
        <source>&amp;Show</source>
        <translation>&amp;Einblenden</translation>
    </message>
</context>
<context>
    <name>unbolt::views::ProgressiveAnimationPanel</name>
    <message>
        <source>Pause</source>
        <translation>Anhalten</translation>
    </message>
    <message>
        <source>Play the step on a loop</source>
        <translation>Den Schritt in einer Schleife abspielen</translation>
    </message>
    <message>
        <source>Previous step</source>
        <translation>Vorheriger Schritt</translation>
    </message>
    <message>
        <source>Next step</source>
        <translation>Nächster Schritt</translation>
    </message>
</context>
<context>
    <name>unbolt::views::SequenceViewPanel</name>
    <message>
        <source>No model yet. Import one with File ▸ Import…</source>
        <translation>Noch kein Modell. Importieren Sie eines mit Datei ▸ Modell importieren…</translation>
    </message>
    <message>
        <source>No sequence yet: preprocess and plan the model.</source>
        <translation>Noch keine Reihenfolge: verarbeiten Sie das Modell vor und planen Sie es.</translation>
    </message>
    <message>
        <source>The sequence has no steps.</source>
        <translation>Die Reihenfolge hat keine Schritte.</translation>
    </message>
    <message>
        <source>%1, step %2</source>
        <translation>%1, Schritt %2</translation>
    </message>
    <message>
        <source>Step %1 of %2</source>
        <translation>Schritt %1 von %2</translation>
    </message>
</context>
<context>
    <name>unbolt::views::StatisticsPanel</name>
    <message>
        <source>%1 ms</source>
        <translation>%1 ms</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>Quantity</source>
        <translation>Größe</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Wert</translation>
    </message>
    <message>
        <source>Model</source>
        <translation>Modell</translation>
    </message>
    <message>
        <source>No model loaded</source>
        <translation>Kein Modell geladen</translation>
    </message>
    <message>
        <source>import one with File ▸ Import…</source>
        <translation>eines importieren mit Datei ▸ Modell importieren…</translation>
    </message>
    <message>
        <source>Parts</source>
        <translation>Bauteile</translation>
    </message>
    <message>
        <source>Triangles</source>
        <translation>Dreiecke</translation>
    </message>
    <message>
        <source>Placed triangles; %1 unique</source>
        <translation>Platzierte Dreiecke; %1 eindeutige</translation>
    </message>
    <message>
        <source>Unique geometries</source>
        <translation>Eindeutige Geometrien</translation>
    </message>
    <message>
        <source>Closed / open parts</source>
        <translation>Geschlossene / offene Bauteile</translation>
    </message>
    <message>
        <source>%1 / %2</source>
        <translation>%1 / %2</translation>
    </message>
    <message>
        <source>Units</source>
        <translation>Einheiten</translation>
    </message>
    <message>
        <source>Preprocessing</source>
        <translation>Vorverarbeitung</translation>
    </message>
    <message>
        <source>Blocking data</source>
        <translation>Blockierungsdaten</translation>
    </message>
    <message>
        <source>not computed yet (Plan ▸ Preprocess…)</source>
        <translation>noch nicht berechnet (Planung ▸ Vorverarbeiten…)</translation>
    </message>
    <message>
        <source>Catalog entries</source>
        <translation>Katalogeinträge</translation>
    </message>
    <message>
        <source>%1 of %2 pairs</source>
        <translation>%1 von %2 Paaren</translation>
    </message>
    <message>
        <source>C-space exhaustion</source>
        <translation>C-Raum-Ausschöpfung</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>Catalog entries / obstacles needed without reuse</source>
        <translation>Katalogeinträge / ohne Wiederverwendung nötige Hindernisse</translation>
    </message>
    <message>
        <source>Primitives</source>
        <translation>Primitive</translation>
    </message>
    <message>
        <source>%1 kept of %2 (%3× fewer)</source>
        <translation>%1 von %2 behalten (%3× weniger)</translation>
    </message>
    <message>
        <source>T_prep</source>
        <translation>T_prep</translation>
    </message>
    <message>
        <source>Preparation %1, catalog %2, contacts %3, sampling %4; %5 backend</source>
        <translation>Vorbereitung %1, Katalog %2, Kontakte %3, Abtastung %4; Backend %5</translation>
    </message>
    <message>
        <source>Erosion ε / contact δ</source>
        <translation>Erosion ε / Kontakt δ</translation>
    </message>
    <message>
        <source>%1 / %2 %3</source>
        <translation>%1 / %2 %3</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>Abtastung</translation>
    </message>
    <message>
        <source>broad %1, dense r = %2, dual N = %3</source>
        <translation>grob %1, fein r = %2, zweiteilig N = %3</translation>
    </message>
    <message>
        <source>off</source>
        <translation>aus</translation>
    </message>
    <message>
        <source>Contacts / overlaps</source>
        <translation>Kontakte / Überlappungen</translation>
    </message>
    <message>
        <source>Blocking store</source>
        <translation>Blockierungsspeicher</translation>
    </message>
    <message>
        <source>%1 bytes</source>
        <translation>%1 Byte</translation>
    </message>
    <message>
        <source>Planning</source>
        <translation>Planung</translation>
    </message>
    <message>
        <source>Interaction</source>
        <translation>Interaktion</translation>
    </message>
    <message>
        <source>Constraints given to the planner</source>
        <translation>Randbedingungen, die der Planer erhält</translation>
    </message>
    <message>
        <source>Steps</source>
        <translation>Schritte</translation>
    </message>
    <message>
        <source>Stuck</source>
        <translation>Blockiert</translation>
    </message>
    <message>
        <source>T_plan</source>
        <translation>T_plan</translation>
    </message>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>The last re-plan, in the background, with the plan cache</source>
        <translation>Die letzte Neuplanung, im Hintergrund, mit dem Plan-Cache</translation>
    </message>
    <message>
        <source>Global</source>
        <translation>Global</translation>
    </message>
    <message>
        <source>Parts locally free but globally blocked at some stage</source>
        <translation>Bauteile, die lokal frei, aber in einer Phase global blockiert sind</translation>
    </message>
    <message>
        <source>Dual</source>
        <translation>Zweiteilig</translation>
    </message>
    <message>
        <source>Parts removed by a dual motion with no straight one free</source>
        <translation>Bauteile, die mit einer zweiteiligen Bewegung entnommen werden, weil keine gerade frei ist</translation>
    </message>
</context>
<context>
    <name>unbolt::views::StepsPanel</name>
    <message>
        <source>No model yet. Import one with File ▸ Import…</source>
        <translation>Noch kein Modell. Importieren Sie eines mit Datei ▸ Modell importieren…</translation>
    </message>
    <message>
        <source>No sequence yet: preprocess the model (Plan ▸ Preprocess…) to plan.</source>
        <translation>Noch keine Reihenfolge: verarbeiten Sie das Modell vor (Planung ▸ Vorverarbeiten…), um zu planen.</translation>
    </message>
    <message>
        <source>Planning…</source>
        <translation>Planung läuft…</translation>
    </message>
    <message numerus="yes">
        <source>%n step(s)</source>
        <translation>
            <numerusform>%n Schritt</numerusform>
            <numerusform>%n Schritte</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>, %n part(s) stay</source>
        <translation>
            <numerusform>, %n Bauteil bleibt</numerusform>
            <numerusform>, %n Bauteile bleiben</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>, &lt;span style='color:#b3261e'&gt;%n stuck&lt;/span&gt; (see Diagnostics)</source>
        <translation>
            <numerusform>, &lt;span style='color:#b3261e'&gt;%n blockiert&lt;/span&gt; (siehe Diagnose)</numerusform>
            <numerusform>, &lt;span style='color:#b3261e'&gt;%n blockiert&lt;/span&gt; (siehe Diagnose)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source> (%n planned)</source>
        <translation>
            <numerusform> (%n geplant)</numerusform>
            <numerusform> (%n geplant)</numerusform>
        </translation>
    </message>
    <message>
        <source>The arrangement no longer fits the plan: %1</source>
        <translation>Die Anordnung passt nicht mehr zum Plan: %1</translation>
    </message>
    <message>
        <source>Group Identical</source>
        <translation>Gleiche gruppieren</translation>
    </message>
    <message>
        <source>Show steps that repeat one constellation with the same motion as one step</source>
        <translation>Schritte, die eine Konstellation mit derselben Bewegung wiederholen, als einen Schritt zeigen</translation>
    </message>
    <message>
        <source>Merge</source>
        <translation>Zusammenfassen</translation>
    </message>
    <message>
        <source>Show the selected steps as one step</source>
        <translation>Die gewählten Schritte als einen Schritt zeigen</translation>
    </message>
    <message>
        <source>Split</source>
        <translation>Aufteilen</translation>
    </message>
    <message>
        <source>Show each motion of the selected step as a step of its own</source>
        <translation>Jede Bewegung des gewählten Schritts als eigenen Schritt zeigen</translation>
    </message>
    <message>
        <source>Reset</source>
        <translation>Zurücksetzen</translation>
    </message>
    <message>
        <source>Back to the computed steps and order</source>
        <translation>Zurück zu den berechneten Schritten und ihrer Reihenfolge</translation>
    </message>
    <message>
        <source>Tools and Actions</source>
        <translation>Werkzeuge und Handgriffe</translation>
    </message>
    <message>
        <source>Size (e.g. 4 mm):</source>
        <translation>Größe (z. B. 4 mm):</translation>
    </message>
    <message>
        <source>Tools at Hand</source>
        <translation>Werkzeuge</translation>
    </message>
    <message>
        <source>Uncheck a hand tool that is not at hand: the steps that need it are planned without their motion</source>
        <translation>Ein nicht verfügbares Werkzeug abwählen: Die Schritte, die es brauchen, werden ohne ihre Bewegung geplant</translation>
    </message>
    <message>
        <source>Callouts</source>
        <translation>Beschriftungen</translation>
    </message>
    <message>
        <source>“%1” on %2</source>
        <translation>„%1“ an %2</translation>
    </message>
    <message>
        <source>Edit Text…</source>
        <translation>Text bearbeiten…</translation>
    </message>
    <message>
        <source>Edit Callout</source>
        <translation>Beschriftung bearbeiten</translation>
    </message>
    <message>
        <source>Label:</source>
        <translation>Text:</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Löschen</translation>
    </message>
    <message>
        <source>Step Display</source>
        <translation>Schrittdarstellung</translation>
    </message>
    <message>
        <source>Highlight Moving Parts</source>
        <translation>Bewegte Bauteile hervorheben</translation>
    </message>
    <message>
        <source>Parts that stay</source>
        <translation>Bleibende Bauteile</translation>
    </message>
    <message>
        <source>Normal</source>
        <translation>Normal</translation>
    </message>
    <message>
        <source>Faded</source>
        <translation>Abgeblendet</translation>
    </message>
    <message>
        <source>Hidden</source>
        <translation>Ausgeblendet</translation>
    </message>
    <message>
        <source>Fade Amount…</source>
        <translation>Abblendstärke…</translation>
    </message>
    <message>
        <source>Fade Amount</source>
        <translation>Abblendstärke</translation>
    </message>
    <message>
        <source>Opacity of faded parts (%):</source>
        <translation>Deckkraft abgeblendeter Bauteile (%):</translation>
    </message>
    <message>
        <source>Parts already removed</source>
        <translation>Bereits entfernte Bauteile</translation>
    </message>
    <message>
        <source>Ghosted</source>
        <translation>Durchscheinend</translation>
    </message>
    <message>
        <source>Use for Every Step</source>
        <translation>Für jeden Schritt verwenden</translation>
    </message>
    <message>
        <source>Use the Default</source>
        <translation>Standard verwenden</translation>
    </message>
</context>
<context>
    <name>unbolt::views::TimelinePanel</name>
    <message>
        <source>The sequence has no steps.</source>
        <translation>Die Reihenfolge hat keine Schritte.</translation>
    </message>
    <message>
        <source>No sequence yet.</source>
        <translation>Noch keine Reihenfolge.</translation>
    </message>
    <message>
        <source>&amp;Show as:</source>
        <translation>&amp;Zeigen als:</translation>
    </message>
    <message>
        <source>Disassembly</source>
        <translation>Demontage</translation>
    </message>
    <message>
        <source>Assembly</source>
        <translation>Montage</translation>
    </message>
    <message>
        <source>Assembly reverses the order of the steps and the direction of every motion</source>
        <translation>Montage kehrt die Reihenfolge der Schritte und die Richtung jeder Bewegung um</translation>
    </message>
    <message>
        <source>Step %1: %2</source>
        <translation>Schritt %1: %2</translation>
    </message>
</context>
<context>
    <name>unbolt::views::ViewportWidget</name>
    <message>
        <source>The 3D view needs OpenGL 3.3; this system offers %1.%2.</source>
        <translation>Die 3D-Ansicht braucht OpenGL 3.3; dieses System bietet %1.%2.</translation>
    </message>
    <message>
        <source>The 3D view could not start its shaders: %1</source>
        <translation>Die 3D-Ansicht konnte ihre Shader nicht starten: %1</translation>
    </message>
    <message>
        <source>&amp;Fit All</source>
        <translation>&amp;Alles einpassen</translation>
    </message>
    <message>
        <source>Fit &amp;Selection</source>
        <translation>A&amp;uswahl einpassen</translation>
    </message>
    <message>
        <source>Fro&amp;nt View</source>
        <translation>&amp;Vorderansicht</translation>
    </message>
    <message>
        <source>&amp;Back View</source>
        <translation>&amp;Rückansicht</translation>
    </message>
    <message>
        <source>&amp;Right View</source>
        <translation>Ansicht von r&amp;echts</translation>
    </message>
    <message>
        <source>&amp;Left View</source>
        <translation>Ansicht von &amp;links</translation>
    </message>
    <message>
        <source>&amp;Top View</source>
        <translation>&amp;Draufsicht</translation>
    </message>
    <message>
        <source>Botto&amp;m View</source>
        <translation>&amp;Untersicht</translation>
    </message>
    <message>
        <source>&amp;Isometric View</source>
        <translation>&amp;Isometrische Ansicht</translation>
    </message>
    <message>
        <source>&amp;Orthographic Projection</source>
        <translation>&amp;Orthografische Projektion</translation>
    </message>
    <message>
        <source>&amp;Hide Selected Parts</source>
        <translation>Gewählte Bauteile aus&amp;blenden</translation>
    </message>
    <message>
        <source>Isolat&amp;e Selected Parts</source>
        <translation>Gewählte Bauteile i&amp;solieren</translation>
    </message>
    <message>
        <source>F&amp;ade Selected Parts</source>
        <translation>Gewählte Bauteile a&amp;bblenden</translation>
    </message>
    <message>
        <source>Sho&amp;w All Parts</source>
        <translation>Alle Bauteile &amp;zeigen</translation>
    </message>
    <message>
        <source>Bo&amp;x Selection</source>
        <translation>&amp;Rechteckauswahl</translation>
    </message>
</context>
<context>
    <name>unbolt::app::SplitStackDialog</name>
    <message>
        <source>Stack</source>
        <translation>Stapel</translation>
    </message>
    <message>
        <source>Split Stack</source>
        <translation>Stapel teilen</translation>
    </message>
    <message>
        <source>Select the separating parts (floors, plates) in the view or the parts tree; the parts between consecutive separators become partitions.</source>
        <translation>Wählen Sie die trennenden Bauteile (Böden, Platten) in der Ansicht oder im Bauteilbaum; die Bauteile zwischen aufeinanderfolgenden Trennern werden zu Baugruppen.</translation>
    </message>
    <message>
        <source>&amp;Use Selection</source>
        <translation>&amp;Auswahl übernehmen</translation>
    </message>
    <message>
        <source>&amp;Name:</source>
        <translation>&amp;Name:</translation>
    </message>
    <message>
        <source>Partition</source>
        <translation>Baugruppe</translation>
    </message>
    <message>
        <source>Parts</source>
        <translation>Bauteile</translation>
    </message>
    <message>
        <source>&amp;Apply</source>
        <translation>&amp;Anwenden</translation>
    </message>
    <message>
        <source>Preprocess the model first: the split needs the parts' contacts.</source>
        <translation>Verarbeiten Sie das Modell zuerst vor: Das Teilen braucht die Kontakte der Bauteile.</translation>
    </message>
    <message numerus="yes">
        <source>Separators: %n part(s)</source>
        <translation>
            <numerusform>Trenner: %n Bauteil</numerusform>
            <numerusform>Trenner: %n Bauteile</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n part(s)</source>
        <translation>
            <numerusform>%n Bauteil</numerusform>
            <numerusform>%n Bauteile</numerusform>
        </translation>
    </message>
    <message>
        <source>No separators selected yet.</source>
        <translation>Noch keine Trenner ausgewählt.</translation>
    </message>
    <message numerus="yes">
        <source>%n partition(s) to fuse.</source>
        <translation>
            <numerusform>%n Baugruppe zu verbinden.</numerusform>
            <numerusform>%n Baugruppen zu verbinden.</numerusform>
        </translation>
    </message>
    <message>
        <source>Parts reaching across a separator stay free: %1.</source>
        <translation>Bauteile, die über einen Trenner reichen, bleiben frei: %1.</translation>
    </message>
</context>
<context>
    <name>unbolt::views::PathPanel</name>
    <message>
        <source>Directions: world axes</source>
        <translation>Richtungen: Weltachsen</translation>
    </message>
    <message>
        <source>Directions: the part's principal axes</source>
        <translation>Richtungen: Hauptachsen des Bauteils</translation>
    </message>
    <message>
        <source>Direction</source>
        <translation>Richtung</translation>
    </message>
    <message>
        <source>Length</source>
        <translation>Länge</translation>
    </message>
    <message>
        <source>Last segment continues to &amp;infinity</source>
        <translation>Letzter Abschnitt führt ins &amp;Unendliche</translation>
    </message>
    <message>
        <source>Follow:</source>
        <translation>Folgen:</translation>
    </message>
    <message>
        <source>Remove &amp;Last</source>
        <translation>&amp;Letzten entfernen</translation>
    </message>
    <message>
        <source>C&amp;lear</source>
        <translation>L&amp;eeren</translation>
    </message>
    <message>
        <source>&amp;Designate Path</source>
        <translation>Pfad &amp;vorgeben</translation>
    </message>
    <message>
        <source>Preprocess the model to draw removal paths.</source>
        <translation>Verarbeiten Sie das Modell vor, um Ausbaupfade zu zeichnen.</translation>
    </message>
    <message>
        <source>Select one part or one fused partition, then click directions in the view.</source>
        <translation>Wählen Sie ein Bauteil oder eine verbundene Baugruppe und klicken Sie dann Richtungen in der Ansicht an.</translation>
    </message>
    <message>
        <source>Path of %1: click a blue direction in the view to add a segment.</source>
        <translation>Pfad von %1: Klicken Sie eine blaue Richtung in der Ansicht an, um einen Abschnitt anzufügen.</translation>
    </message>
    <message>
        <source>The path is free.</source>
        <translation>Der Pfad ist frei.</translation>
    </message>
    <message>
        <source>Segment %1 collides with %2.</source>
        <translation>Abschnitt %1 stößt an %2.</translation>
    </message>
</context>
<context>
    <name>unbolt::views::RemovalPanel</name>
    <message>
        <source>Principal axis %1</source>
        <translation>Hauptachse %1</translation>
    </message>
    <message>
        <source>World %1</source>
        <translation>Welt %1</translation>
    </message>
    <message>
        <source>Dual: %1 then %2</source>
        <translation>Zweiteilig: %1, dann %2</translation>
    </message>
    <message>
        <source>Direction %1</source>
        <translation>Richtung %1</translation>
    </message>
    <message>
        <source>Vector %1</source>
        <translation>Vektor %1</translation>
    </message>
    <message>
        <source>Path of %1 segments</source>
        <translation>Pfad aus %1 Abschnitten</translation>
    </message>
    <message>
        <source>Motion</source>
        <translation>Bewegung</translation>
    </message>
    <message>
        <source>Blocked by</source>
        <translation>Blockiert durch</translation>
    </message>
    <message>
        <source>&amp;Designate</source>
        <translation>&amp;Vorgeben</translation>
    </message>
    <message>
        <source>Make the chosen motion the unit's removal action</source>
        <translation>Die gewählte Bewegung zur Ausbaubewegung der Einheit machen</translation>
    </message>
    <message>
        <source>E&amp;xclude Direction</source>
        <translation>Richtung a&amp;usschließen</translation>
    </message>
    <message>
        <source>Never use the chosen motion's direction, for any part (e.g. no tool from below)</source>
        <translation>Die Richtung der gewählten Bewegung für kein Bauteil verwenden (z. B. kein Werkzeug von unten)</translation>
    </message>
    <message>
        <source>within</source>
        <translation>innerhalb</translation>
    </message>
    <message>
        <source>Vector:</source>
        <translation>Vektor:</translation>
    </message>
    <message>
        <source>Designate &amp;Vector</source>
        <translation>V&amp;ektor vorgeben</translation>
    </message>
    <message>
        <source>Exclude V&amp;ector</source>
        <translation>Vektor aus&amp;schließen</translation>
    </message>
    <message>
        <source>Preprocess the model to see how its parts come out.</source>
        <translation>Verarbeiten Sie das Modell vor, um zu sehen, wie seine Bauteile herauskommen.</translation>
    </message>
    <message>
        <source>Select one part or one fused partition to see its removal motions.</source>
        <translation>Wählen Sie ein Bauteil oder eine verbundene Baugruppe, um ihre Ausbaubewegungen zu sehen.</translation>
    </message>
    <message numerus="yes">
        <source>%1: blockers among the parts present when the plan removes it (%n removed before).</source>
        <translation>
            <numerusform>%1: Blockierer unter den Bauteilen, die noch da sind, wenn der Plan es ausbaut (%n vorher ausgebaut).</numerusform>
            <numerusform>%1: Blockierer unter den Bauteilen, die noch da sind, wenn der Plan es ausbaut (%n vorher ausgebaut).</numerusform>
        </translation>
    </message>
    <message>
        <source>The motions could not be computed: %1</source>
        <translation>Die Bewegungen ließen sich nicht berechnen: %1</translation>
    </message>
    <message>
        <source>excluded direction</source>
        <translation>ausgeschlossene Richtung</translation>
    </message>
    <message>
        <source>free</source>
        <translation>frei</translation>
    </message>
    <message>
        <source>%1 is free.</source>
        <translation>%1 ist frei.</translation>
    </message>
    <message>
        <source>%1 is blocked by %2.</source>
        <translation>%1 wird blockiert durch %2.</translation>
    </message>
</context>
<context>
    <name>unbolt::views::ManualLayout</name>
    <message>
        <source>Attach %1</source>
        <translation>%1 anbringen</translation>
    </message>
    <message>
        <source>Remove %1</source>
        <translation>%1 entfernen</translation>
    </message>
</context>
<context>
    <name>unbolt::views::ManualPrinter</name>
    <message>
        <source>Assembly</source>
        <translation>Baugruppe</translation>
    </message>
    <message>
        <source>%1: cannot write (%2)</source>
        <translation>%1: kann nicht geschrieben werden (%2)</translation>
    </message>
    <message>
        <source>%1: cannot make the folder</source>
        <translation>%1: der Ordner kann nicht angelegt werden</translation>
    </message>
    <message>
        <source>%1: cannot write</source>
        <translation>%1: kann nicht geschrieben werden</translation>
    </message>
    <message>
        <source>%1, step %2</source>
        <translation>%1, Schritt %2</translation>
    </message>
    <message>
        <source>Assembly instructions</source>
        <translation>Montageanleitung</translation>
    </message>
    <message>
        <source>Disassembly instructions</source>
        <translation>Demontageanleitung</translation>
    </message>
    <message>
        <source>%1 steps · %2 parts</source>
        <translation>%1 Schritte · %2 Teile</translation>
    </message>
    <message>
        <source>Bill of materials</source>
        <translation>Stückliste</translation>
    </message>
    <message>
        <source>Bill of materials (continued)</source>
        <translation>Stückliste (Fortsetzung)</translation>
    </message>
    <message>
        <source>Page %1 of %2</source>
        <translation>Seite %1 von %2</translation>
    </message>
    <message>
        <source>+%1 more</source>
        <translation>+%1 weitere</translation>
    </message>
</context>
<context>
    <name>unbolt::model::StepAuthoring</name>
    <message numerus="yes">
        <source>%1 and %n more</source>
        <translation>
            <numerusform>%1 und %n weiteres</numerusform>
            <numerusform>%1 und %n weitere</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 cannot come out there: %2 still blocks its motion.</source>
        <translation>%1 kann dort nicht heraus: %2 blockiert seine Bewegung noch.</translation>
    </message>
    <message>
        <source>Taking out %1 there leaves %2 floating.</source>
        <translation>%1 dort herauszunehmen lässt %2 lose zurück.</translation>
    </message>
    <message>
        <source>%1 belongs to %2, which is not taken out yet.</source>
        <translation>%1 gehört zu %2, das noch nicht herausgenommen ist.</translation>
    </message>
    <message>
        <source>There is no sequence yet.</source>
        <translation>Es gibt noch keine Reihenfolge.</translation>
    </message>
    <message>
        <source>No step to move.</source>
        <translation>Kein Schritt zum Verschieben.</translation>
    </message>
    <message>
        <source>The steps are already there.</source>
        <translation>Die Schritte stehen bereits dort.</translation>
    </message>
    <message>
        <source>Select two or more steps to merge.</source>
        <translation>Wählen Sie zwei oder mehr Schritte zum Zusammenfassen.</translation>
    </message>
    <message>
        <source>Steps of different sub-assemblies cannot be merged.</source>
        <translation>Schritte verschiedener Unterbaugruppen lassen sich nicht zusammenfassen.</translation>
    </message>
    <message>
        <source>No step to split.</source>
        <translation>Kein Schritt zum Aufteilen.</translation>
    </message>
    <message>
        <source>The step is one motion of one unit: there is nothing to split.</source>
        <translation>Der Schritt ist eine Bewegung einer Einheit: Es gibt nichts aufzuteilen.</translation>
    </message>
    <message>
        <source>No identical steps to group.</source>
        <translation>Keine gleichen Schritte zum Gruppieren.</translation>
    </message>
    <message>
        <source>%1 × %2</source>
        <translation>%1 × %2</translation>
    </message>
</context>
<context>
    <name>unbolt::model::StepTools</name>
    <message>
        <source>Unscrew</source>
        <translation>Herausdrehen</translation>
    </message>
    <message>
        <source>Screw in</source>
        <translation>Eindrehen</translation>
    </message>
    <message>
        <source>Lift</source>
        <translation>Anheben</translation>
    </message>
    <message>
        <source>Push</source>
        <translation>Drücken</translation>
    </message>
    <message>
        <source>Pull</source>
        <translation>Ziehen</translation>
    </message>
    <message>
        <source>Hex key</source>
        <translation>Innensechskantschlüssel</translation>
    </message>
    <message>
        <source>Screwdriver</source>
        <translation>Schraubendreher</translation>
    </message>
    <message>
        <source>Hammer</source>
        <translation>Hammer</translation>
    </message>
    <message>
        <source>Wrench</source>
        <translation>Schraubenschlüssel</translation>
    </message>
</context>
<context>
    <name>unbolt::model::Reimport</name>
    <message>
        <source>The revised model has the same parts at the same places.</source>
        <translation>Das überarbeitete Modell hat dieselben Bauteile an denselben Stellen.</translation>
    </message>
    <message numerus="yes">
        <source>Added (%n): %1</source>
        <translation>
            <numerusform>Hinzugekommen (%n): %1</numerusform>
            <numerusform>Hinzugekommen (%n): %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Removed (%n): %1</source>
        <translation>
            <numerusform>Entfernt (%n): %1</numerusform>
            <numerusform>Entfernt (%n): %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Moved (%n): %1</source>
        <translation>
            <numerusform>Verschoben (%n): %1</numerusform>
            <numerusform>Verschoben (%n): %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Geometry changed (%n): %1</source>
        <translation>
            <numerusform>Geometrie geändert (%n): %1</numerusform>
            <numerusform>Geometrie geändert (%n): %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Renamed (%n): %1</source>
        <translation>
            <numerusform>Umbenannt (%n): %1</numerusform>
            <numerusform>Umbenannt (%n): %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Not kept (%n):</source>
        <translation>
            <numerusform>Nicht übernommen (%n):</numerusform>
            <numerusform>Nicht übernommen (%n):</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 (now %2)</source>
        <translation>%1 (jetzt %2)</translation>
    </message>
    <message>
        <source>%1 (%2): a part is gone</source>
        <translation>%1 (%2): ein Bauteil fehlt</translation>
    </message>
    <message>
        <source>Partition "%1"</source>
        <translation>Partition „%1“</translation>
    </message>
    <message>
        <source>Designated motion</source>
        <translation>Vorgegebene Bewegung</translation>
    </message>
    <message>
        <source>Target</source>
        <translation>Ziel</translation>
    </message>
    <message>
        <source>Base part</source>
        <translation>Basisteil</translation>
    </message>
    <message>
        <source>Notes of a step</source>
        <translation>Notizen eines Schritts</translation>
    </message>
    <message>
        <source>Step "%1"</source>
        <translation>Schritt „%1“</translation>
    </message>
    <message>
        <source>Tools of a step</source>
        <translation>Werkzeuge eines Schritts</translation>
    </message>
    <message>
        <source>View of a step</source>
        <translation>Ansicht eines Schritts</translation>
    </message>
    <message>
        <source>Callout &quot;%1&quot;</source>
        <translation>Beschriftung „%1“</translation>
    </message>
</context>
<context>
    <name>unbolt::views</name>
    <message>
        <source>Attach %1</source>
        <translation>%1 anbringen</translation>
    </message>
    <message>
        <source>Remove %1</source>
        <translation>%1 entfernen</translation>
    </message>
</context>
<context>
    <name>unbolt::model::ProjectFile</name>
    <message>
        <source>the views of the steps</source>
        <translation>die Ansichten der Schritte</translation>
    </message>
    <message>
        <source>a part of the blocking data is missing</source>
        <translation>ein Teil der Blockierdaten fehlt</translation>
    </message>
</context>
<context>
    <name>unbolt::model::WebManual</name>
    <message>
        <source>Attach %1</source>
        <translation>%1 anbringen</translation>
    </message>
    <message>
        <source>Remove %1</source>
        <translation>%1 entfernen</translation>
    </message>
    <message>
        <source>Disassembly</source>
        <translation>Demontage</translation>
    </message>
    <message>
        <source>Assembly</source>
        <translation>Montage</translation>
    </message>
    <message>
        <source>Previous</source>
        <translation>Zurück</translation>
    </message>
    <message>
        <source>Next</source>
        <translation>Weiter</translation>
    </message>
    <message>
        <source>Play the step again</source>
        <translation>Schritt noch einmal abspielen</translation>
    </message>
    <message>
        <source>Steps</source>
        <translation>Schritte</translation>
    </message>
    <message>
        <source>Parts</source>
        <translation>Bauteile</translation>
    </message>
    <message>
        <source>Step %1 of %2</source>
        <translation>Schritt %1 von %2</translation>
    </message>
    <message>
        <source>This sequence has no steps.</source>
        <translation>Diese Reihenfolge hat keine Schritte.</translation>
    </message>
    <message>
        <source>The web manual&apos;s %1 is missing from this build</source>
        <translation>Die Datei %1 der Web-Anleitung fehlt in diesem Build</translation>
    </message>
    <message>
        <source>%1: cannot write (%2)</source>
        <translation>%1: kann nicht geschrieben werden (%2)</translation>
    </message>
    <message>
        <source>%1: cannot create the folder</source>
        <translation>%1: der Ordner kann nicht angelegt werden</translation>
    </message>
    <message>
        <source>%1: cannot read back (%2)</source>
        <translation>%1: kann nicht zurückgelesen werden (%2)</translation>
    </message>
</context>
<context>
    <name>unbolt::model::AssemblyInfo</name>
    <message>
        <source>Blocking geometry: %1</source>
        <translation>Blockiergeometrie: %1</translation>
    </message>
    <message numerus="yes">
        <source>%n open part(s) closed volumetrically (deviation at most %1 %2)</source>
        <translation>
            <numerusform>%n offenes Bauteil volumetrisch geschlossen (Abweichung höchstens %1 %2)</numerusform>
            <numerusform>%n offene Bauteile volumetrisch geschlossen (Abweichung höchstens %1 %2)</numerusform>
        </translation>
    </message>
    <message>
        <source>; still open: %1</source>
        <translation>; noch offen: %1</translation>
    </message>
</context>
<context>
    <name>Undo Commands</name>
    <message>
        <source>Add Callout</source>
        <translation>Beschriftung hinzufügen</translation>
    </message>
    <message>
        <source>Change Available Tools</source>
        <translation>Verfügbare Werkzeuge ändern</translation>
    </message>
    <message>
        <source>Change Default Step Display</source>
        <translation>Standard-Schrittdarstellung ändern</translation>
    </message>
    <message>
        <source>Change Planning Settings</source>
        <translation>Planungseinstellungen ändern</translation>
    </message>
    <message>
        <source>Change Preprocessing Settings</source>
        <translation>Vorverarbeitungseinstellungen ändern</translation>
    </message>
    <message>
        <source>Change Step Display</source>
        <translation>Schrittdarstellung ändern</translation>
    </message>
    <message>
        <source>Collapse Partition</source>
        <translation>Baugruppe auflösen</translation>
    </message>
    <message>
        <source>Delete Callout</source>
        <translation>Beschriftung löschen</translation>
    </message>
    <message>
        <source>Designate Cascaded Path</source>
        <translation>Mehrstufigen Pfad festlegen</translation>
    </message>
    <message>
        <source>Designate Removal Action</source>
        <translation>Entnahmebewegung festlegen</translation>
    </message>
    <message>
        <source>Disable Constraint</source>
        <translation>Randbedingung deaktivieren</translation>
    </message>
    <message>
        <source>Discard Blocking Data</source>
        <translation>Blockierdaten verwerfen</translation>
    </message>
    <message>
        <source>Edit Callout</source>
        <translation>Beschriftung bearbeiten</translation>
    </message>
    <message>
        <source>Edit Step Notes</source>
        <translation>Schrittnotizen bearbeiten</translation>
    </message>
    <message>
        <source>Edit Step Title</source>
        <translation>Schritttitel bearbeiten</translation>
    </message>
    <message>
        <source>Enable Constraint</source>
        <translation>Randbedingung aktivieren</translation>
    </message>
    <message>
        <source>Exclude Direction</source>
        <translation>Richtung ausschließen</translation>
    </message>
    <message>
        <source>Group Identical Steps</source>
        <translation>Gleiche Schritte zusammenfassen</translation>
    </message>
    <message>
        <source>Import Model</source>
        <translation>Modell importieren</translation>
    </message>
    <message>
        <source>Merge Steps</source>
        <translation>Schritte zusammenführen</translation>
    </message>
    <message>
        <source>Move Steps</source>
        <translation>Schritte verschieben</translation>
    </message>
    <message>
        <source>Plan Sequence</source>
        <translation>Reihenfolge planen</translation>
    </message>
    <message>
        <source>Preprocess</source>
        <translation>Vorverarbeiten</translation>
    </message>
    <message>
        <source>Re-import Model</source>
        <translation>Modell neu importieren</translation>
    </message>
    <message>
        <source>Remove Constraint</source>
        <translation>Randbedingung entfernen</translation>
    </message>
    <message>
        <source>Rename Part</source>
        <translation>Bauteil umbenennen</translation>
    </message>
    <message>
        <source>Rename Partition</source>
        <translation>Baugruppe umbenennen</translation>
    </message>
    <message>
        <source>Replace Model</source>
        <translation>Modell ersetzen</translation>
    </message>
    <message>
        <source>Reset Step Arrangement</source>
        <translation>Schrittanordnung zurücksetzen</translation>
    </message>
    <message>
        <source>Reset Step View</source>
        <translation>Schrittansicht zurücksetzen</translation>
    </message>
    <message>
        <source>Save View for Step</source>
        <translation>Ansicht für Schritt speichern</translation>
    </message>
    <message>
        <source>Set Step Tools</source>
        <translation>Schrittwerkzeuge festlegen</translation>
    </message>
    <message>
        <source>Split Step</source>
        <translation>Schritt aufteilen</translation>
    </message>
    <message>
        <source>Use Step Display for Every Step</source>
        <translation>Schrittdarstellung für jeden Schritt verwenden</translation>
    </message>
    <message numerus="yes">
        <source>Change Colour of %n Part(s)</source>
        <translation>
            <numerusform>Farbe von %n Bauteil ändern</numerusform>
            <numerusform>Farbe von %n Bauteilen ändern</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Collapse %n Partition(s)</source>
        <translation>
            <numerusform>%n Baugruppe auflösen</numerusform>
            <numerusform>%n Baugruppen auflösen</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Fuse %n Part(s)</source>
        <translation>
            <numerusform>%n Bauteil verbinden</numerusform>
            <numerusform>%n Bauteile verbinden</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Hide %n Part(s)</source>
        <translation>
            <numerusform>%n Bauteil ausblenden</numerusform>
            <numerusform>%n Bauteile ausblenden</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Propagate Fuse to %n Recurrence(s)</source>
        <translation>
            <numerusform>Verbindung auf %n Wiederholung übertragen</numerusform>
            <numerusform>Verbindung auf %n Wiederholungen übertragen</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Propagate Removal Action to %n Recurrence(s)</source>
        <translation>
            <numerusform>Entnahmebewegung auf %n Wiederholung übertragen</numerusform>
            <numerusform>Entnahmebewegung auf %n Wiederholungen übertragen</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Remove %n Constraint(s)</source>
        <translation>
            <numerusform>%n Randbedingung entfernen</numerusform>
            <numerusform>%n Randbedingungen entfernen</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Set %n Target(s)</source>
        <translation>
            <numerusform>%n Ziel festlegen</numerusform>
            <numerusform>%n Ziele festlegen</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Show %n Part(s)</source>
        <translation>
            <numerusform>%n Bauteil einblenden</numerusform>
            <numerusform>%n Bauteile einblenden</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Split Stack into %n Partition(s)</source>
        <translation>
            <numerusform>Stapel in %n Baugruppe teilen</numerusform>
            <numerusform>Stapel in %n Baugruppen teilen</numerusform>
        </translation>
    </message>
</context>
</TS>
