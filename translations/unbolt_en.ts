<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US">
<context>
    <name>unbolt::app::MainWindow</name>
    <message numerus="yes">
        <source>Imported %n part(s)</source>
        <translation>
            <numerusform>Imported %n part</numerusform>
            <numerusform>Imported %n parts</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>, %n dropped</source>
        <translation>
            <numerusform>, %n dropped</numerusform>
            <numerusform>, %n dropped</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Plan: %n step(s) in %1 ms</source>
        <translation>
            <numerusform>Plan: %n step in %1 ms</numerusform>
            <numerusform>Plan: %n steps in %1 ms</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>, %n stuck</source>
        <translation>
            <numerusform>, %n stuck</numerusform>
            <numerusform>, %n stuck</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n part(s) selected</source>
        <translation>
            <numerusform>%n part selected</numerusform>
            <numerusform>%n parts selected</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n instance(s) of the selection&apos;s constellation, highlighted.</source>
        <translation>
            <numerusform>%n instance of the selection&apos;s constellation, highlighted.</numerusform>
            <numerusform>%n instances of the selection&apos;s constellation, highlighted.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Propagated to %n recurrence(s).</source>
        <translation>
            <numerusform>Propagated to %n recurrence.</numerusform>
            <numerusform>Propagated to %n recurrences.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>unbolt::app::SplitStackDialog</name>
    <message numerus="yes">
        <source>Separators: %n part(s)</source>
        <translation>
            <numerusform>Separators: %n part</numerusform>
            <numerusform>Separators: %n parts</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n part(s)</source>
        <translation>
            <numerusform>%n part</numerusform>
            <numerusform>%n parts</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n partition(s) to fuse.</source>
        <translation>
            <numerusform>%n partition to fuse.</numerusform>
            <numerusform>%n partitions to fuse.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>unbolt::model::ConstraintListModel</name>
    <message numerus="yes">
        <source>… (%n parts)</source>
        <translation>
            <numerusform>… (%n part)</numerusform>
            <numerusform>… (%n parts)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>path of %n segment(s)</source>
        <translation>
            <numerusform>path of %n segment</numerusform>
            <numerusform>path of %n segments</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>unbolt::views::RemovalPanel</name>
    <message numerus="yes">
        <source>%1: blockers among the parts present when the plan removes it (%n removed before).</source>
        <translation>
            <numerusform>%1: blockers among the parts present when the plan removes it (%n removed before).</numerusform>
            <numerusform>%1: blockers among the parts present when the plan removes it (%n removed before).</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>unbolt::views::StepsPanel</name>
    <message numerus="yes">
        <source>%n step(s)</source>
        <translation>
            <numerusform>%n step</numerusform>
            <numerusform>%n steps</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>, %n part(s) stay</source>
        <translation>
            <numerusform>, %n part stays</numerusform>
            <numerusform>, %n parts stay</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>, &lt;span style=&apos;color:#b3261e&apos;&gt;%n stuck&lt;/span&gt; (see Diagnostics)</source>
        <translation>
            <numerusform>, &lt;span style=&apos;color:#b3261e&apos;&gt;%n stuck&lt;/span&gt; (see Diagnostics)</numerusform>
            <numerusform>, &lt;span style=&apos;color:#b3261e&apos;&gt;%n stuck&lt;/span&gt; (see Diagnostics)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source> (%n planned)</source>
        <translation>
            <numerusform> (%n planned)</numerusform>
            <numerusform> (%n planned)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>unbolt::model::StepAuthoring</name>
    <message numerus="yes">
        <source>%1 and %n more</source>
        <translation>
            <numerusform>%1 and %n more</numerusform>
            <numerusform>%1 and %n more</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>unbolt::model::SequenceStepModel</name>
    <message numerus="yes">
        <source>%n motion(s)</source>
        <translation>
            <numerusform>%n motion</numerusform>
            <numerusform>%n motions</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>unbolt::model::Reimport</name>
    <message numerus="yes">
        <source>Added (%n): %1</source>
        <translation>
            <numerusform>Added (%n): %1</numerusform>
            <numerusform>Added (%n): %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Removed (%n): %1</source>
        <translation>
            <numerusform>Removed (%n): %1</numerusform>
            <numerusform>Removed (%n): %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Moved (%n): %1</source>
        <translation>
            <numerusform>Moved (%n): %1</numerusform>
            <numerusform>Moved (%n): %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Geometry changed (%n): %1</source>
        <translation>
            <numerusform>Geometry changed (%n): %1</numerusform>
            <numerusform>Geometry changed (%n): %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Renamed (%n): %1</source>
        <translation>
            <numerusform>Renamed (%n): %1</numerusform>
            <numerusform>Renamed (%n): %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Not kept (%n):</source>
        <translation>
            <numerusform>Not kept (%n):</numerusform>
            <numerusform>Not kept (%n):</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>unbolt::model::AssemblyImport</name>
    <message numerus="yes">
        <source>%n open part(s) closed volumetrically for blocking (the shown mesh is unchanged; the closed copy deviates at most %1% of the part's size)</source>
        <translation>
            <numerusform>%n open part closed volumetrically for blocking (the shown mesh is unchanged; the closed copy deviates at most %1% of the part's size)</numerusform>
            <numerusform>%n open parts closed volumetrically for blocking (the shown mesh is unchanged; the closed copy deviates at most %1% of the part's size)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n of the closed geometries had holes too wide to tell inside from outside: a skin half a voxel thick around the surface stands for them: %1</source>
        <translation>
            <numerusform>%n of the closed geometries had holes too wide to tell inside from outside: a skin half a voxel thick around the surface stands for them: %1</numerusform>
            <numerusform>%n of the closed geometries had holes too wide to tell inside from outside: a skin half a voxel thick around the surface stands for them: %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n open geometry(ies) could not be closed within the fidelity bound and stay open for blocking (slower, less reliable): %1</source>
        <translation>
            <numerusform>%n open geometry could not be closed within the fidelity bound and stay open for blocking (slower, less reliable): %1</numerusform>
            <numerusform>%n open geometries could not be closed within the fidelity bound and stay open for blocking (slower, less reliable): %1</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>unbolt::model::AssemblyInfo</name>
    <message numerus="yes">
        <source>%n open part(s) closed volumetrically (deviation at most %1 %2)</source>
        <translation>
            <numerusform>%n open part closed volumetrically (deviation at most %1 %2)</numerusform>
            <numerusform>%n open parts closed volumetrically (deviation at most %1 %2)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>Undo Commands</name>
    <message numerus="yes">
        <source>Change Colour of %n Part(s)</source>
        <translation>
            <numerusform>Change Colour of %n Part</numerusform>
            <numerusform>Change Colour of %n Parts</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Collapse %n Partition(s)</source>
        <translation>
            <numerusform>Collapse %n Partition</numerusform>
            <numerusform>Collapse %n Partitions</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Fuse %n Part(s)</source>
        <translation>
            <numerusform>Fuse %n Part</numerusform>
            <numerusform>Fuse %n Parts</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Hide %n Part(s)</source>
        <translation>
            <numerusform>Hide %n Part</numerusform>
            <numerusform>Hide %n Parts</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Propagate Fuse to %n Recurrence(s)</source>
        <translation>
            <numerusform>Propagate Fuse to %n Recurrence</numerusform>
            <numerusform>Propagate Fuse to %n Recurrences</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Propagate Removal Action to %n Recurrence(s)</source>
        <translation>
            <numerusform>Propagate Removal Action to %n Recurrence</numerusform>
            <numerusform>Propagate Removal Action to %n Recurrences</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Remove %n Constraint(s)</source>
        <translation>
            <numerusform>Remove %n Constraint</numerusform>
            <numerusform>Remove %n Constraints</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Set %n Target(s)</source>
        <translation>
            <numerusform>Set %n Target</numerusform>
            <numerusform>Set %n Targets</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Show %n Part(s)</source>
        <translation>
            <numerusform>Show %n Part</numerusform>
            <numerusform>Show %n Parts</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Split Stack into %n Partition(s)</source>
        <translation>
            <numerusform>Split Stack into %n Partition</numerusform>
            <numerusform>Split Stack into %n Partitions</numerusform>
        </translation>
    </message>
</context>
</TS>
