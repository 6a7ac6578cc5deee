<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US">
<context>
    <name>LayoutStore</name>
    <message>
        <source>cannot write %1</source>
        <translation>cannot write %1</translation>
    </message>
</context>
<context>
    <name>MeshLoader</name>
    <message>
        <source>Cannot read the mesh %1: no such file</source>
        <translation>Cannot read the mesh %1: no such file</translation>
    </message>
    <message>
        <source>Cannot read the mesh %1: %2</source>
        <translation>Cannot read the mesh %1: %2</translation>
    </message>
    <message>
        <source>Cannot read the mesh %1: it holds no triangles</source>
        <translation>Cannot read the mesh %1: it holds no triangles</translation>
    </message>
    <message>
        <source>its glb header asks for more bytes than the %1 it holds</source>
        <translation>its glb header asks for more bytes than the %1 it holds</translation>
    </message>
</context>
<context>
    <name>ViewInputs</name>
    <message>
        <source>attitude quaternion, J2000 to body</source>
        <translation>attitude quaternion, J2000 to body</translation>
    </message>
    <message>
        <source>Sun direction, body frame</source>
        <translation>Sun direction, body frame</translation>
    </message>
    <message>
        <source>determined Sun direction, body frame</source>
        <translation>determined Sun direction, body frame</translation>
    </message>
    <message>
        <source>spacecraft position, J2000</source>
        <translation>spacecraft position, J2000</translation>
    </message>
    <message>
        <source>Sun direction, J2000</source>
        <translation>Sun direction, J2000</translation>
    </message>
    <message>
        <source>wing 1 angle</source>
        <translation>wing 1 angle</translation>
    </message>
    <message>
        <source>wing 1 offset</source>
        <translation>wing 1 offset</translation>
    </message>
    <message>
        <source>wing 1 width</source>
        <translation>wing 1 width</translation>
    </message>
    <message>
        <source>wing 1 height</source>
        <translation>wing 1 height</translation>
    </message>
    <message>
        <source>wing 1 side</source>
        <translation>wing 1 side</translation>
    </message>
    <message>
        <source>wing 2 angle</source>
        <translation>wing 2 angle</translation>
    </message>
    <message>
        <source>wing 2 offset</source>
        <translation>wing 2 offset</translation>
    </message>
    <message>
        <source>wing 2 width</source>
        <translation>wing 2 width</translation>
    </message>
    <message>
        <source>wing 2 height</source>
        <translation>wing 2 height</translation>
    </message>
    <message>
        <source>wing 2 side</source>
        <translation>wing 2 side</translation>
    </message>
    <message>
        <source>no field %1</source>
        <translation>no field %1</translation>
    </message>
    <message>
        <source>%1 has %2 elements, %3 needed</source>
        <translation>%1 has %2 elements, %3 needed</translation>
    </message>
    <message>
        <source>coarse Sun sensors (prefix of CSS1..CSS8)</source>
        <translation>coarse Sun sensors (prefix of CSS1..CSS8)</translation>
    </message>
</context>
<context>
    <name>leme::gui::DelayedProgress</name>
    <message>
        <source>Leme</source>
        <translation>Leme</translation>
    </message>
</context>
<context>
    <name>leme::gui::HistoryFeature</name>
    <message>
        <source>History</source>
        <translation>History</translation>
    </message>
</context>
<context>
    <name>leme::gui::HistoryPanel</name>
    <message>
        <source>Node</source>
        <translation>Node</translation>
    </message>
    <message>
        <source>Title</source>
        <translation>Title</translation>
    </message>
    <message>
        <source>Span (s)</source>
        <translation>Span (s)</translation>
    </message>
    <message>
        <source>Horizon</source>
        <translation>Horizon</translation>
    </message>
    <message>
        <source>Go to the start of the node</source>
        <translation>Go to the start of the node</translation>
    </message>
    <message>
        <source>Previous recorded frame</source>
        <translation>Previous recorded frame</translation>
    </message>
    <message>
        <source>Play backward</source>
        <translation>Play backward</translation>
    </message>
    <message>
        <source>Pause the playback</source>
        <translation>Pause the playback</translation>
    </message>
    <message>
        <source>Play forward</source>
        <translation>Play forward</translation>
    </message>
    <message>
        <source>Next recorded frame</source>
        <translation>Next recorded frame</translation>
    </message>
    <message>
        <source>Go to the end of the node</source>
        <translation>Go to the end of the node</translation>
    </message>
    <message>
        <source>Jump to a time of the node's history</source>
        <translation>Jump to a time of the node's history</translation>
    </message>
    <message>
        <source>Playback acceleration: simulated seconds per wall second</source>
        <translation>Playback acceleration: simulated seconds per wall second</translation>
    </message>
    <message>
        <source>Branch here</source>
        <translation>Branch here</translation>
    </message>
    <message>
        <source>Create a child node at the playback time and continue live from there</source>
        <translation>Create a child node at the playback time and continue live from there</translation>
    </message>
    <message>
        <source>Notes on this node: what was tried, what was seen</source>
        <translation>Notes on this node: what was tried, what was seen</translation>
    </message>
    <message>
        <source>Save note</source>
        <translation>Save note</translation>
    </message>
    <message>
        <source>Speed:</source>
        <translation>Speed:</translation>
    </message>
    <message>
        <source>Title:</source>
        <translation>Title:</translation>
    </message>
    <message>
        <source>Note:</source>
        <translation>Note:</translation>
    </message>
    <message>
        <source>%1 – %2</source>
        <translation>%1 – %2</translation>
    </message>
    <message>
        <source>No session. File &gt; Record session… records the run; File &gt; Open session… opens a recorded one.</source>
        <translation>No session. File &gt; Record session… records the run; File &gt; Open session… opens a recorded one.</translation>
    </message>
    <message>
        <source>Session %1</source>
        <translation>Session %1</translation>
    </message>
    <message>
        <source>Recording node %1 into %2: the run is live.</source>
        <translation>Recording node %1 into %2: the run is live.</translation>
    </message>
    <message>
        <source>Playing back node %1 of %2: the views show the recording.</source>
        <translation>Playing back node %1 of %2: the views show the recording.</translation>
    </message>
    <message>
        <source>t = %1 s</source>
        <translation>t = %1 s</translation>
    </message>
</context>
<context>
    <name>leme::gui::MainWindow</name>
    <message>
        <source>Leme</source>
        <translation>Leme</translation>
    </message>
    <message>
        <source>&amp;Open scenario…</source>
        <translation>&amp;Open scenario…</translation>
    </message>
    <message>
        <source>&amp;Store snapshot…</source>
        <translation>&amp;Store snapshot…</translation>
    </message>
    <message>
        <source>&amp;Restore snapshot…</source>
        <translation>&amp;Restore snapshot…</translation>
    </message>
    <message>
        <source>&amp;Run</source>
        <translation>&amp;Run</translation>
    </message>
    <message>
        <source>Run or hold the simulation (Space)</source>
        <translation>Run or hold the simulation (Space)</translation>
    </message>
    <message>
        <source>S&amp;tep</source>
        <translation>S&amp;tep</translation>
    </message>
    <message>
        <source>Run the next scheduled instant, then hold (.)</source>
        <translation>Run the next scheduled instant, then hold (.)</translation>
    </message>
    <message>
        <source>As fast as possible</source>
        <translation>As fast as possible</translation>
    </message>
    <message>
        <source>Real time</source>
        <translation>Real time</translation>
    </message>
    <message>
        <source>Accelerated</source>
        <translation>Accelerated</translation>
    </message>
    <message>
        <source>Acceleration factor: simulated seconds per wall second</source>
        <translation>Acceleration factor: simulated seconds per wall second</translation>
    </message>
    <message>
        <source>Event log</source>
        <translation>Event log</translation>
    </message>
    <message>
        <source>Console</source>
        <translation>Console</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;File</translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation>Open &amp;recent</translation>
    </message>
    <message>
        <source>&amp;Export log…</source>
        <translation>&amp;Export log…</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Quit</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Edit</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Undo</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Redo</translation>
    </message>
    <message>
        <source>&amp;Find field</source>
        <translation>&amp;Find field</translation>
    </message>
    <message>
        <source>&amp;Simulation</source>
        <translation>&amp;Simulation</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;View</translation>
    </message>
    <message>
        <source>Reset &amp;layout</source>
        <translation>Reset &amp;layout</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Language</translation>
    </message>
    <message>
        <source>System</source>
        <translation>System</translation>
    </message>
    <message>
        <source>English</source>
        <translation>English</translation>
    </message>
    <message>
        <source>Português (Brasil)</source>
        <translation>Português (Brasil)</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Help</translation>
    </message>
    <message>
        <source>&amp;About Leme</source>
        <translation>&amp;About Leme</translation>
    </message>
    <message>
        <source>About Leme</source>
        <translation>About Leme</translation>
    </message>
    <message>
        <source>&lt;b&gt;Leme&lt;/b&gt; — a workbench to steer a running spacecraft simulation by hand, after the steering facility of Hoffmann's INPE thesis (2014).</source>
        <translation>&lt;b&gt;Leme&lt;/b&gt; — a workbench to steer a running spacecraft simulation by hand, after the steering facility of Hoffmann's INPE thesis (2014).</translation>
    </message>
    <message>
        <source>Simulation</source>
        <translation>Simulation</translation>
    </message>
    <message>
        <source>Pace:</source>
        <translation>Pace:</translation>
    </message>
    <message>
        <source>Open scenario</source>
        <translation>Open scenario</translation>
    </message>
    <message>
        <source>Leme scenarios (*.leme)</source>
        <translation>Leme scenarios (*.leme)</translation>
    </message>
    <message>
        <source>%1 — Leme</source>
        <translation>%1 — Leme</translation>
    </message>
    <message>
        <source>Loading %1…</source>
        <translation>Loading %1…</translation>
    </message>
    <message>
        <source>Could not load %1</source>
        <translation>Could not load %1</translation>
    </message>
    <message>
        <source>The scenario %1 could not be loaded.</source>
        <translation>The scenario %1 could not be loaded.</translation>
    </message>
    <message>
        <source>Loaded %1: %2 fields</source>
        <translation>Loaded %1: %2 fields</translation>
    </message>
    <message>
        <source>Breakpoint: %1</source>
        <translation>Breakpoint: %1</translation>
    </message>
    <message>
        <source>&amp;Hold</source>
        <translation>&amp;Hold</translation>
    </message>
    <message>
        <source>Store snapshot</source>
        <translation>Store snapshot</translation>
    </message>
    <message>
        <source>Leme snapshots (*.lsnap)</source>
        <translation>Leme snapshots (*.lsnap)</translation>
    </message>
    <message>
        <source>Storing snapshot…</source>
        <translation>Storing snapshot…</translation>
    </message>
    <message>
        <source>Snapshot stored in %1</source>
        <translation>Snapshot stored in %1</translation>
    </message>
    <message>
        <source>Restore snapshot</source>
        <translation>Restore snapshot</translation>
    </message>
    <message>
        <source>Leme snapshots (*.lsnap);;All files (*)</source>
        <translation>Leme snapshots (*.lsnap);;All files (*)</translation>
    </message>
    <message>
        <source>Restoring snapshot…</source>
        <translation>Restoring snapshot…</translation>
    </message>
    <message>
        <source>Snapshot restored from %1</source>
        <translation>Snapshot restored from %1</translation>
    </message>
    <message>
        <source>Applied</source>
        <translation>Applied</translation>
    </message>
    <message>
        <source>Applied: %1</source>
        <translation>Applied: %1</translation>
    </message>
    <message>
        <source>Refused: %1</source>
        <translation>Refused: %1</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>Language</translation>
    </message>
    <message>
        <source>The language changes the next time Leme starts.</source>
        <translation>The language changes the next time Leme starts.</translation>
    </message>
    <message>
        <source>Open &amp;session…</source>
        <translation>Open &amp;session…</translation>
    </message>
    <message>
        <source>Open a recorded session folder: its history tree and playback</source>
        <translation>Open a recorded session folder: its history tree and playback</translation>
    </message>
    <message>
        <source>Record s&amp;ession…</source>
        <translation>Record s&amp;ession…</translation>
    </message>
    <message>
        <source>Record the run from now on into a session folder (history tree, playback, branches)</source>
        <translation>Record the run from now on into a session folder (history tree, playback, branches)</translation>
    </message>
    <message>
        <source>Could not open the session: %1</source>
        <translation>Could not open the session: %1</translation>
    </message>
    <message>
        <source>Open session</source>
        <translation>Open session</translation>
    </message>
    <message>
        <source>The session could not be opened: %1</source>
        <translation>The session could not be opened: %1</translation>
    </message>
    <message>
        <source>Session: %1</source>
        <translation>Session: %1</translation>
    </message>
    <message>
        <source>&amp;Save layout as scenario default</source>
        <translation>&amp;Save layout as scenario default</translation>
    </message>
    <message>
        <source>Write the panels, plots and bound widgets into the scenario's workbench.ini, for whoever opens it next</source>
        <translation>Write the panels, plots and bound widgets into the scenario's workbench.ini, for whoever opens it next</translation>
    </message>
    <message>
        <source>Layout saved in %1</source>
        <translation>Layout saved in %1</translation>
    </message>
    <message>
        <source>Save layout</source>
        <translation>Save layout</translation>
    </message>
    <message>
        <source>Back to the scenario's default layout, or Leme's</source>
        <translation>Back to the scenario's default layout, or Leme's</translation>
    </message>
    <message>
        <source>Open session folder</source>
        <translation>Open session folder</translation>
    </message>
    <message>
        <source>%1 is not a session folder (it has no session.txt).</source>
        <translation>%1 is not a session folder (it has no session.txt).</translation>
    </message>
    <message>
        <source>Record session into a new folder</source>
        <translation>Record session into a new folder</translation>
    </message>
    <message>
        <source>Record session</source>
        <translation>Record session</translation>
    </message>
    <message>
        <source>Title of the first node:</source>
        <translation>Title of the first node:</translation>
    </message>
    <message>
        <source>run</source>
        <translation>run</translation>
    </message>
    <message>
        <source>Quit Leme</source>
        <translation>Quit Leme</translation>
    </message>
    <message>
        <source>The note on this session's node is not saved.</source>
        <translation>The note on this session's node is not saved.</translation>
    </message>
    <message>
        <source>Steering during playback</source>
        <translation>Steering during playback</translation>
    </message>
    <message>
        <source>Branch here</source>
        <translation>Branch here</translation>
    </message>
    <message>
        <source>Replay &amp;journal…</source>
        <translation>Replay &amp;journal…</translation>
    </message>
    <message>
        <source>Schedule the commands of a journal file on this run (checked whole first)</source>
        <translation>Schedule the commands of a journal file on this run (checked whole first)</translation>
    </message>
    <message>
        <source>Replay journal</source>
        <translation>Replay journal</translation>
    </message>
    <message>
        <source>Leme journals (*.journal);;All files (*)</source>
        <translation>Leme journals (*.journal);;All files (*)</translation>
    </message>
    <message>
        <source>Journal %1 scheduled</source>
        <translation>Journal %1 scheduled</translation>
    </message>
    <message>
        <source>The journal %1 was not scheduled; nothing of it was applied.</source>
        <translation>The journal %1 was not scheduled; nothing of it was applied.</translation>
    </message>
    <message>
        <source>%1 is not a scenario: a scenario is a folder holding scenario.leme, or a .leme file</source>
        <translation>%1 is not a scenario: a scenario is a folder holding scenario.leme, or a .leme file</translation>
    </message>
    <message>
        <source>The journal %1 was not scheduled: %2</source>
        <translation>The journal %1 was not scheduled: %2</translation>
    </message>
    <message>
        <source>a snapshot is not restored while a recorded session plays back: use Branch here first</source>
        <translation>a snapshot is not restored while a recorded session plays back: use Branch here first</translation>
    </message>
    <message>
        <source>a snapshot is not restored while a session records: its node would go back in time</source>
        <translation>a snapshot is not restored while a session records: its node would go back in time</translation>
    </message>
    <message>
        <source>a journal is not replayed while a recorded session plays back: use Branch here first</source>
        <translation>a journal is not replayed while a recorded session plays back: use Branch here first</translation>
    </message>
</context>
<context>
    <name>leme::gui::SessionController</name>
    <message>
        <source>Open a scenario first.</source>
        <translation>Open a scenario first.</translation>
    </message>
    <message>
        <source>Branch from the playback to record live.</source>
        <translation>Branch from the playback to record live.</translation>
    </message>
    <message>
        <source>its scenario could not be loaded</source>
        <translation>its scenario could not be loaded</translation>
    </message>
    <message>
        <source>the scenario %1 has changed since this session was recorded (models, fields or tasks differ)</source>
        <translation>the scenario %1 has changed since this session was recorded (models, fields or tasks differ)</translation>
    </message>
    <message>
        <source>Choose a node and a time first.</source>
        <translation>Choose a node and a time first.</translation>
    </message>
    <message>
        <source>The branch failed: %1</source>
        <translation>The branch failed: %1</translation>
    </message>
    <message>
        <source>Opening node %1 of the session…</source>
        <translation>Opening node %1 of the session…</translation>
    </message>
    <message>
        <source>A title is one line of text, without control characters.</source>
        <translation>A title is one line of text, without control characters.</translation>
    </message>
</context>
<context>
    <name>leme::gui::SimulationStatus</name>
    <message>
        <source>no scenario</source>
        <translation>no scenario</translation>
    </message>
    <message>
        <source>loading</source>
        <translation>loading</translation>
    </message>
    <message>
        <source>held</source>
        <translation>held</translation>
    </message>
    <message>
        <source>running</source>
        <translation>running</translation>
    </message>
    <message>
        <source>storing</source>
        <translation>storing</translation>
    </message>
    <message>
        <source>restoring</source>
        <translation>restoring</translation>
    </message>
    <message>
        <source>exited</source>
        <translation>exited</translation>
    </message>
    <message>
        <source>as fast as possible</source>
        <translation>as fast as possible</translation>
    </message>
    <message>
        <source>real time</source>
        <translation>real time</translation>
    </message>
    <message>
        <source>accelerated ×%1</source>
        <translation>accelerated ×%1</translation>
    </message>
    <message>
        <source>Simulation time, and the epoch time in UTC</source>
        <translation>Simulation time, and the epoch time in UTC</translation>
    </message>
    <message>
        <source>What the simulation is doing, and its pace</source>
        <translation>What the simulation is doing, and its pace</translation>
    </message>
    <message>
        <source>Speed achieved over the last second</source>
        <translation>Speed achieved over the last second</translation>
    </message>
    <message>
        <source>Instants that started late in real time</source>
        <translation>Instants that started late in real time</translation>
    </message>
    <message>
        <source>t = — s</source>
        <translation>t = — s</translation>
    </message>
    <message>
        <source>× —</source>
        <translation>× —</translation>
    </message>
    <message>
        <source>overruns: 0</source>
        <translation>overruns: 0</translation>
    </message>
    <message>
        <source>t = %1 s  |  %2</source>
        <translation>t = %1 s  |  %2</translation>
    </message>
    <message>
        <source>overruns: %1</source>
        <translation>overruns: %1</translation>
    </message>
    <message>
        <source>× %1 real time</source>
        <translation>× %1 real time</translation>
    </message>
    <message>
        <source>× 0 real time</source>
        <translation>× 0 real time</translation>
    </message>
</context>
<context>
    <name>leme::gui::SimulationWorker</name>
    <message>
        <source>the simulation was closed</source>
        <translation>the simulation was closed</translation>
    </message>
    <message>
        <source>no scenario is open</source>
        <translation>no scenario is open</translation>
    </message>
</context>
<context>
    <name>leme::gui::SteeringController</name>
    <message>
        <source>Steering is off while a recorded session plays back: use Branch here to steer from this moment</source>
        <translation>Steering is off while a recorded session plays back: use Branch here to steer from this moment</translation>
    </message>
</context>
<context>
    <name>leme::gui::binding::BindingManager</name>
    <message>
        <source>Bind widget</source>
        <translation>Bind widget</translation>
    </message>
    <message>
        <source>The widget could not be bound: %1</source>
        <translation>The widget could not be bound: %1</translation>
    </message>
    <message>
        <source>%1 — %2%3</source>
        <translation>%1 — %2%3</translation>
    </message>
    <message>
        <source> (force)</source>
        <translation> (force)</translation>
    </message>
    <message>
        <source>[bindings]: %1 on %2 not restored: %3</source>
        <translation>[bindings]: %1 on %2 not restored: %3</translation>
    </message>
</context>
<context>
    <name>leme::gui::binding::BindingsFeature</name>
    <message>
        <source>&amp;Bind widget…</source>
        <translation>&amp;Bind widget…</translation>
    </message>
    <message>
        <source>&amp;Bound widgets</source>
        <translation>&amp;Bound widgets</translation>
    </message>
</context>
<context>
    <name>leme::gui::binding::FieldBinding</name>
    <message>
        <source>no scenario is loaded</source>
        <translation>no scenario is loaded</translation>
    </message>
    <message>
        <source>no field %1</source>
        <translation>no field %1</translation>
    </message>
    <message>
        <source>the field %1 is not in the frames</source>
        <translation>the field %1 is not in the frames</translation>
    </message>
    <message>
        <source>%1 steers one field; %2 is a model</source>
        <translation>%1 steers one field; %2 is a model</translation>
    </message>
    <message>
        <source>%1: the %2 of %3 could be any of %4</source>
        <translation>%1: the %2 of %3 could be any of %4</translation>
    </message>
    <message>
        <source>%1 needs a field %2 (or ending in _%2) in %3</source>
        <translation>%1 needs a field %2 (or ending in _%2) in %3</translation>
    </message>
    <message>
        <source> or </source>
        <translation> or </translation>
    </message>
    <message>
        <source>%1: %2 %3</source>
        <translation>%1: %2 %3</translation>
    </message>
    <message>
        <source>no widget type '%1'</source>
        <translation>no widget type '%1'</translation>
    </message>
    <message>
        <source>a binding to the fields of %1 takes no scale, bias, limits or threshold</source>
        <translation>a binding to the fields of %1 takes no scale, bias, limits or threshold</translation>
    </message>
    <message>
        <source>no entry point %1 to trigger</source>
        <translation>no entry point %1 to trigger</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1: %2, then %3</source>
        <translation>%1: %2, then %3</translation>
    </message>
    <message>
        <source>the widget %1 cannot be bound: it declares no USER property (the steering contract of widgets/steering_value.h)</source>
        <translation>the widget %1 cannot be bound: it declares no USER property (the steering contract of widgets/steering_value.h)</translation>
    </message>
    <message>
        <source>the widget %1 cannot be bound: its USER property %2 is a %3, not a QList&lt;double&gt;</source>
        <translation>the widget %1 cannot be bound: its USER property %2 is a %3, not a QList&lt;double&gt;</translation>
    </message>
    <message>
        <source>the widget %1 cannot be bound: its USER property %2 needs READ, WRITE and NOTIFY</source>
        <translation>the widget %1 cannot be bound: its USER property %2 needs READ, WRITE and NOTIFY</translation>
    </message>
    <message>
        <source>the widget %1 steers %2 numbers, %3 has %4</source>
        <translation>the widget %1 steers %2 numbers, %3 has %4</translation>
    </message>
    <message>
        <source>the widget %1 cannot be bound: its dragging property is not a readable bool</source>
        <translation>the widget %1 cannot be bound: its dragging property is not a readable bool</translation>
    </message>
    <message>
        <source>the adapter's scale, bias, limits and threshold must be numbers</source>
        <translation>the adapter's scale, bias, limits and threshold must be numbers</translation>
    </message>
    <message>
        <source>the adapter's scale cannot be 0</source>
        <translation>the adapter's scale cannot be 0</translation>
    </message>
    <message>
        <source>the adapter's minimum is above its maximum</source>
        <translation>the adapter's minimum is above its maximum</translation>
    </message>
    <message>
        <source>the adapter's threshold cannot be negative</source>
        <translation>the adapter's threshold cannot be negative</translation>
    </message>
</context>
<context>
    <name>leme::gui::binding::LinkageDialog</name>
    <message>
        <source>Bind widget</source>
        <translation>Bind widget</translation>
    </message>
    <message>
        <source>Search fields</source>
        <translation>Search fields</translation>
    </message>
    <message>
        <source>Set</source>
        <translation>Set</translation>
    </message>
    <message>
        <source>Force</source>
        <translation>Force</translation>
    </message>
    <message>
        <source>Through a steering adapter</source>
        <translation>Through a steering adapter</translation>
    </message>
    <message>
        <source>Minimum</source>
        <translation>Minimum</translation>
    </message>
    <message>
        <source>Maximum</source>
        <translation>Maximum</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(none)</translation>
    </message>
    <message>
        <source>Scale</source>
        <translation>Scale</translation>
    </message>
    <message>
        <source>Bias</source>
        <translation>Bias</translation>
    </message>
    <message>
        <source>Threshold</source>
        <translation>Threshold</translation>
    </message>
    <message>
        <source>Trigger</source>
        <translation>Trigger</translation>
    </message>
    <message>
        <source>Widget</source>
        <translation>Widget</translation>
    </message>
    <message>
        <source>Command</source>
        <translation>Command</translation>
    </message>
    <message>
        <source>Field</source>
        <translation>Field</translation>
    </message>
    <message>
        <source>Choose a field to steer.</source>
        <translation>Choose a field to steer.</translation>
    </message>
    <message>
        <source>%1 (%2, %3): no widget can steer this field.</source>
        <translation>%1 (%2, %3): no widget can steer this field.</translation>
    </message>
    <message>
        <source>Fields for any widget</source>
        <translation>Fields for any widget</translation>
    </message>
    <message>
        <source>Fields a %1 can steer</source>
        <translation>Fields a %1 can steer</translation>
    </message>
    <message>
        <source>%1 (model): %2</source>
        <translation>%1 (model): %2</translation>
    </message>
    <message>
        <source>%1 (model): %2, then %3</source>
        <translation>%1 (model): %2, then %3</translation>
    </message>
</context>
<context>
    <name>leme::gui::breakpoints::BreakpointsDialog</name>
    <message>
        <source>Breakpoints</source>
        <translation>Breakpoints</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>Rules</source>
        <translation>Rules</translation>
    </message>
    <message>
        <source>Mode</source>
        <translation>Mode</translation>
    </message>
    <message>
        <source>Enabled</source>
        <translation>Enabled</translation>
    </message>
    <message>
        <source>e.g. high-rate</source>
        <translation>e.g. high-rate</translation>
    </message>
    <message>
        <source>PATH OP VALUE; PATH changes; ENTRYPOINT runs</source>
        <translation>PATH OP VALUE; PATH changes; ENTRYPOINT runs</translation>
    </message>
    <message>
        <source>All rules at once</source>
        <translation>All rules at once</translation>
    </message>
    <message>
        <source>&amp;Add</source>
        <translation>&amp;Add</translation>
    </message>
    <message>
        <source>Breakpoint %1</source>
        <translation>Breakpoint %1</translation>
    </message>
    <message>
        <source>Re&amp;move</source>
        <translation>Re&amp;move</translation>
    </message>
    <message>
        <source>Name:</source>
        <translation>Name:</translation>
    </message>
    <message>
        <source>Rules:</source>
        <translation>Rules:</translation>
    </message>
    <message>
        <source>Rule refused: %1</source>
        <translation>Rule refused: %1</translation>
    </message>
    <message>
        <source>A breakpoint needs at least one rule.</source>
        <translation>A breakpoint needs at least one rule.</translation>
    </message>
    <message>
        <source>Breakpoint %1 added</source>
        <translation>Breakpoint %1 added</translation>
    </message>
    <message>
        <source>Breakpoint %1 removed</source>
        <translation>Breakpoint %1 removed</translation>
    </message>
    <message>
        <source>Breakpoint %1 enabled</source>
        <translation>Breakpoint %1 enabled</translation>
    </message>
    <message>
        <source>Breakpoint %1 disabled</source>
        <translation>Breakpoint %1 disabled</translation>
    </message>
    <message>
        <source>all</source>
        <translation>all</translation>
    </message>
    <message>
        <source>any</source>
        <translation>any</translation>
    </message>
    <message>
        <source>Hit: %1</source>
        <translation>Hit: %1</translation>
    </message>
</context>
<context>
    <name>leme::gui::breakpoints::BreakpointsFeature</name>
    <message>
        <source>&amp;Breakpoints…</source>
        <translation>&amp;Breakpoints…</translation>
    </message>
    <message>
        <source>Breakpoint on %1</source>
        <translation>Breakpoint on %1</translation>
    </message>
    <message>
        <source>Rule (PATH OP VALUE with OP one of &lt; &lt;= &gt; &gt;= == != crosses, or PATH changes; ';' between rules):</source>
        <translation>Rule (PATH OP VALUE with OP one of &lt; &lt;= &gt; &gt;= == != crosses, or PATH changes; ';' between rules):</translation>
    </message>
</context>
<context>
    <name>leme::gui::plots::PlotDocks</name>
    <message>
        <source>New &amp;plot</source>
        <translation>New &amp;plot</translation>
    </message>
    <message>
        <source>Open another plot, tabbed with the first</source>
        <translation>Open another plot, tabbed with the first</translation>
    </message>
    <message>
        <source>Plots</source>
        <translation>Plots</translation>
    </message>
    <message>
        <source>Plot %1</source>
        <translation>Plot %1</translation>
    </message>
</context>
<context>
    <name>leme::gui::plots::PlotPanel</name>
    <message>
        <source>Time (s)</source>
        <translation>Time (s)</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <source>Follow</source>
        <translation>Follow</translation>
    </message>
    <message>
        <source>Fit the axes to the data as it comes; zoom (drag a rectangle, wheel) or pan (middle button, Shift+drag) to look closer</source>
        <translation>Fit the axes to the data as it comes; zoom (drag a rectangle, wheel) or pan (middle button, Shift+drag) to look closer</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>Clear</translation>
    </message>
    <message>
        <source>Export PNG…</source>
        <translation>Export PNG…</translation>
    </message>
    <message>
        <source>Export CSV…</source>
        <translation>Export CSV…</translation>
    </message>
    <message>
        <source>Drag fields here from the model tree, or use its "Plot" action</source>
        <translation>Drag fields here from the model tree, or use its "Plot" action</translation>
    </message>
    <message>
        <source>Export plot</source>
        <translation>Export plot</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>PNG images (*.png)</translation>
    </message>
    <message>
        <source>Export plot data</source>
        <translation>Export plot data</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>CSV files (*.csv)</translation>
    </message>
</context>
<context>
    <name>leme::gui::plots::PlotsFeature</name>
    <message>
        <source>[plots]: %1 is not a field this scenario can plot</source>
        <translation>[plots]: %1 is not a field this scenario can plot</translation>
    </message>
</context>
<context>
    <name>leme::gui::scheduler::SchedulerFeature</name>
    <message>
        <source>Scheduler</source>
        <translation>Scheduler</translation>
    </message>
</context>
<context>
    <name>leme::gui::scheduler::SchedulerPanel</name>
    <message>
        <source>Task</source>
        <translation>Task</translation>
    </message>
    <message>
        <source>Entry points</source>
        <translation>Entry points</translation>
    </message>
    <message>
        <source>Period</source>
        <translation>Period</translation>
    </message>
    <message>
        <source>Next run</source>
        <translation>Next run</translation>
    </message>
    <message>
        <source>Runs left</source>
        <translation>Runs left</translation>
    </message>
    <message>
        <source>Last (µs)</source>
        <translation>Last (µs)</translation>
    </message>
    <message>
        <source>Mean (µs)</source>
        <translation>Mean (µs)</translation>
    </message>
    <message>
        <source>Max (µs)</source>
        <translation>Max (µs)</translation>
    </message>
    <message>
        <source>Load (%)</source>
        <translation>Load (%)</translation>
    </message>
    <message>
        <source>Processing time: wall-clock time of each task's run, and the share of its period it takes at real time</source>
        <translation>Processing time: wall-clock time of each task's run, and the share of its period it takes at real time</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>Refresh</translation>
    </message>
    <message>
        <source>not scheduled</source>
        <translation>not scheduled</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>once</source>
        <translation>once</translation>
    </message>
    <message>
        <source>for ever</source>
        <translation>for ever</translation>
    </message>
    <message>
        <source>Thread</source>
        <translation>Thread</translation>
    </message>
    <message>
        <source>Threads</source>
        <translation>Threads</translation>
    </message>
    <message>
        <source>Tasks</source>
        <translation>Tasks</translation>
    </message>
    <message>
        <source>assign %1: no thread %2</source>
        <translation>assign %1: no thread %2</translation>
    </message>
    <message>
        <source>reschedule %1: %2</source>
        <translation>reschedule %1: %2</translation>
    </message>
</context>
<context>
    <name>leme::gui::scheduler::SchedulerPlot</name>
    <message>
        <source>Cycle time per thread (ms)</source>
        <translation>Cycle time per thread (ms)</translation>
    </message>
    <message>
        <source>Processing time per task (ms)</source>
        <translation>Processing time per task (ms)</translation>
    </message>
    <message>
        <source>Simulation time (s)</source>
        <translation>Simulation time (s)</translation>
    </message>
    <message>
        <source>Whole instant</source>
        <translation>Whole instant</translation>
    </message>
    <message>
        <source>Thread %1</source>
        <translation>Thread %1</translation>
    </message>
</context>
<context>
    <name>leme::gui::scheduler::ThreadLane</name>
    <message>
        <source>New thread</source>
        <translation>New thread</translation>
    </message>
    <message>
        <source>Drop a task here to run it on a thread of its own</source>
        <translation>Drop a task here to run it on a thread of its own</translation>
    </message>
    <message>
        <source>Thread 0 (simulation)</source>
        <translation>Thread 0 (simulation)</translation>
    </message>
    <message>
        <source>Thread %1</source>
        <translation>Thread %1</translation>
    </message>
    <message>
        <source>Task</source>
        <translation>Task</translation>
    </message>
    <message>
        <source>Period (s)</source>
        <translation>Period (s)</translation>
    </message>
    <message>
        <source>Last / mean (ms)</source>
        <translation>Last / mean (ms)</translation>
    </message>
    <message>
        <source>Double-click to reschedule: a period, and optionally an offset (the task then runs at offset + k × period)</source>
        <translation>Double-click to reschedule: a period, and optionally an offset (the task then runs at offset + k × period)</translation>
    </message>
    <message>
        <source>Drag a task to another lane to run it on that thread</source>
        <translation>Drag a task to another lane to run it on that thread</translation>
    </message>
    <message>
        <source>Thread 0 (simulation): %1 ms an instant</source>
        <translation>Thread 0 (simulation): %1 ms an instant</translation>
    </message>
    <message>
        <source>Thread %1: %2 ms an instant</source>
        <translation>Thread %1: %2 ms an instant</translation>
    </message>
    <message>
        <source>not scheduled</source>
        <translation>not scheduled</translation>
    </message>
    <message>
        <source>once</source>
        <translation>once</translation>
    </message>
</context>
<context>
    <name>leme::gui::scheduler::ThreadLanes</name>
    <message>
        <source>%1 stays where it is: within a thread, tasks run in schedule order, so that the results are the same whatever the threads. Move it to another thread instead.</source>
        <translation>%1 stays where it is: within a thread, tasks run in schedule order, so that the results are the same whatever the threads. Move it to another thread instead.</translation>
    </message>
</context>
<context>
    <name>leme::gui::scripts::ScriptsFeature</name>
    <message>
        <source>Scripts</source>
        <translation>Scripts</translation>
    </message>
</context>
<context>
    <name>leme::gui::scripts::ScriptsPanel</name>
    <message>
        <source>Save and reload</source>
        <translation>Save and reload</translation>
    </message>
    <message>
        <source>Reload</source>
        <translation>Reload</translation>
    </message>
    <message>
        <source>Write the file; the simulation takes the new code between two instants</source>
        <translation>Write the file; the simulation takes the new code between two instants</translation>
    </message>
    <message>
        <source>Load the file again as it is on disk (journaled: reload INSTANCE)</source>
        <translation>Load the file again as it is on disk (journaled: reload INSTANCE)</translation>
    </message>
    <message>
        <source>This scenario has no Python model (docs/python.md).</source>
        <translation>This scenario has no Python model (docs/python.md).</translation>
    </message>
    <message>
        <source>Cannot read %1</source>
        <translation>Cannot read %1</translation>
    </message>
    <message>
        <source>Cannot write %1</source>
        <translation>Cannot write %1</translation>
    </message>
    <message>
        <source>%1 reloaded</source>
        <translation>%1 reloaded</translation>
    </message>
    <message>
        <source>Cannot edit %1: it is not UTF-8 text</source>
        <translation>Cannot edit %1: it is not UTF-8 text</translation>
    </message>
</context>
<context>
    <name>leme::gui::serial_obc::SerialObcFeature</name>
    <message>
        <source>Serial OBC</source>
        <translation>Serial OBC</translation>
    </message>
</context>
<context>
    <name>leme::gui::serial_obc::SerialObcPanel</name>
    <message>
        <source>Serial device of the on-board computer</source>
        <translation>Serial device of the on-board computer</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>Refresh</translation>
    </message>
    <message>
        <source>None</source>
        <translation>None</translation>
    </message>
    <message>
        <source>Odd</source>
        <translation>Odd</translation>
    </message>
    <message>
        <source>Even</source>
        <translation>Even</translation>
    </message>
    <message>
        <source>RTS/CTS</source>
        <translation>RTS/CTS</translation>
    </message>
    <message>
        <source>XON/XOFF</source>
        <translation>XON/XOFF</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>Connect</translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation>Disconnect</translation>
    </message>
    <message>
        <source>Port</source>
        <translation>Port</translation>
    </message>
    <message>
        <source>Baud</source>
        <translation>Baud</translation>
    </message>
    <message>
        <source>Parity</source>
        <translation>Parity</translation>
    </message>
    <message>
        <source>Flow control</source>
        <translation>Flow control</translation>
    </message>
    <message>
        <source>Last frames (hexadecimal)</source>
        <translation>Last frames (hexadecimal)</translation>
    </message>
    <message>
        <source>This scenario has no ObcIF model.</source>
        <translation>This scenario has no ObcIF model.</translation>
    </message>
    <message>
        <source>refused: %1</source>
        <translation>refused: %1</translation>
    </message>
    <message>
        <source>Connected to %1</source>
        <translation>Connected to %1</translation>
    </message>
    <message>
        <source>Not connected</source>
        <translation>Not connected</translation>
    </message>
    <message>
        <source>LINK FAULT: commands held</source>
        <translation>LINK FAULT: commands held</translation>
    </message>
    <message>
        <source>Frames sent %1, received %2, bad %3, garbage bytes %4, dropped %5
Round trip %6 ms, OBC cycle %7, last commands %8 s ago
Torque %9 N·m</source>
        <translation>Frames sent %1, received %2, bad %3, garbage bytes %4, dropped %5
Round trip %6 ms, OBC cycle %7, last commands %8 s ago
Torque %9 N·m</translation>
    </message>
    <message>
        <source>sent      %1
received  %2</source>
        <translation>sent      %1
received  %2</translation>
    </message>
    <message>
        <source>refused: %1%2: %3</source>
        <translation>refused: %1%2: %3</translation>
    </message>
</context>
<context>
    <name>leme::gui::share::ShareFeature</name>
    <message>
        <source>Share</source>
        <translation>Share</translation>
    </message>
    <message>
        <source>&amp;Share the simulation...</source>
        <translation>&amp;Share the simulation...</translation>
    </message>
    <message>
        <source>Not shared.</source>
        <translation>Not shared.</translation>
    </message>
    <message>
        <source>Open a scenario first.</source>
        <translation>Open a scenario first.</translation>
    </message>
    <message>
        <source>The scenario closed; the next one is shared too.</source>
        <translation>The scenario closed; the next one is shared too.</translation>
    </message>
    <message>
        <source>Not shared: %1</source>
        <translation>Not shared: %1</translation>
    </message>
</context>
<context>
    <name>leme::gui::share::SharePanel</name>
    <message>
        <source>This computer only (127.0.0.1)</source>
        <translation>This computer only (127.0.0.1)</translation>
    </message>
    <message>
        <source>The network (all interfaces)</source>
        <translation>The network (all interfaces)</translation>
    </message>
    <message>
        <source>any free port</source>
        <translation>any free port</translation>
    </message>
    <message>
        <source>Clients watch only</source>
        <translation>Clients watch only</translation>
    </message>
    <message>
        <source>Start sharing</source>
        <translation>Start sharing</translation>
    </message>
    <message>
        <source>Not shared.</source>
        <translation>Not shared.</translation>
    </message>
    <message>
        <source>Client</source>
        <translation>Client</translation>
    </message>
    <message>
        <source>From</source>
        <translation>From</translation>
    </message>
    <message>
        <source>Steers</source>
        <translation>Steers</translation>
    </message>
    <message>
        <source>Commands</source>
        <translation>Commands</translation>
    </message>
    <message>
        <source>Malformed</source>
        <translation>Malformed</translation>
    </message>
    <message>
        <source>Listen on</source>
        <translation>Listen on</translation>
    </message>
    <message>
        <source>Port</source>
        <translation>Port</translation>
    </message>
    <message>
        <source>Address</source>
        <translation>Address</translation>
    </message>
    <message>
        <source>Watch only</source>
        <translation>Watch only</translation>
    </message>
    <message>
        <source>Token</source>
        <translation>Token</translation>
    </message>
    <message>
        <source>Stop sharing</source>
        <translation>Stop sharing</translation>
    </message>
    <message>
        <source>Shared on the network: anyone with the token can %1.</source>
        <translation>Shared on the network: anyone with the token can %1.</translation>
    </message>
    <message>
        <source>watch</source>
        <translation>watch</translation>
    </message>
    <message>
        <source>steer</source>
        <translation>steer</translation>
    </message>
    <message>
        <source>Shared with this computer only.</source>
        <translation>Shared with this computer only.</translation>
    </message>
    <message>
        <source>no</source>
        <translation>no</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>yes</translation>
    </message>
</context>
<context>
    <name>leme::gui::thermal::ThermalFeature</name>
    <message>
        <source>Thermal</source>
        <translation>Thermal</translation>
    </message>
</context>
<context>
    <name>leme::gui::thermal::ThermalPanel</name>
    <message>
        <source>Click a node of a strip to plot its temperature</source>
        <translation>Click a node of a strip to plot its temperature</translation>
    </message>
    <message>
        <source>This scenario has no thermal network.</source>
        <translation>This scenario has no thermal network.</translation>
    </message>
    <message>
        <source>%1 K (%2 °C)</source>
        <translation>%1 K (%2 °C)</translation>
    </message>
    <message>
        <source>%1 K</source>
        <translation>%1 K</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>on</source>
        <translation>on</translation>
    </message>
    <message>
        <source>off</source>
        <translation>off</translation>
    </message>
</context>
<context>
    <name>leme::gui::views3d::ViewInputsPanel</name>
    <message>
        <source>Input</source>
        <translation>Input</translation>
    </message>
    <message>
        <source>What</source>
        <translation>What</translation>
    </message>
    <message>
        <source>Field</source>
        <translation>Field</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <source>A scenario names these fields in its workbench.ini, section [views] (key = input).</source>
        <translation>A scenario names these fields in its workbench.ini, section [views] (key = input).</translation>
    </message>
    <message>
        <source>fed</source>
        <translation>fed</translation>
    </message>
</context>
<context>
    <name>leme::gui::views3d::Views3DFeature</name>
    <message>
        <source>No OpenGL: the 3D view is not available.</source>
        <translation>No OpenGL: the 3D view is not available.</translation>
    </message>
    <message>
        <source>Attitude</source>
        <translation>Attitude</translation>
    </message>
    <message>
        <source>Orbit</source>
        <translation>Orbit</translation>
    </message>
    <message>
        <source>View inputs</source>
        <translation>View inputs</translation>
    </message>
</context>
<context>
    <name>leme::views::AttitudeView</name>
    <message>
        <source>Where the camera looks from</source>
        <translation>Where the camera looks from</translation>
    </message>
    <message>
        <source>Free camera</source>
        <translation>Free camera</translation>
    </message>
    <message>
        <source>From the Sun</source>
        <translation>From the Sun</translation>
    </message>
    <message>
        <source>From CSS%1</source>
        <translation>From CSS%1</translation>
    </message>
    <message>
        <source>Edit panels</source>
        <translation>Edit panels</translation>
    </message>
    <message>
        <source>Drag the green handles to change the wings' offset, width and height</source>
        <translation>Drag the green handles to change the wings' offset, width and height</translation>
    </message>
    <message>
        <source>Grid step the handles snap to</source>
        <translation>Grid step the handles snap to</translation>
    </message>
    <message>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <source>Body mesh…</source>
        <translation>Body mesh…</translation>
    </message>
    <message>
        <source>Body mesh</source>
        <translation>Body mesh</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Browse…</translation>
    </message>
    <message>
        <source>Meshes (*.gltf *.glb *.obj *.stl);;All files (*)</source>
        <translation>Meshes (*.gltf *.glb *.obj *.stl);;All files (*)</translation>
    </message>
    <message>
        <source>File (empty: the cubes)</source>
        <translation>File (empty: the cubes)</translation>
    </message>
    <message>
        <source>Scale</source>
        <translation>Scale</translation>
    </message>
    <message>
        <source>Offset (x, y, z)</source>
        <translation>Offset (x, y, z)</translation>
    </message>
    <message>
        <source>Body mesh shown</source>
        <translation>Body mesh shown</translation>
    </message>
    <message>
        <source>Edit mode: drag a green handle; it snaps to %1 m</source>
        <translation>Edit mode: drag a green handle; it snaps to %1 m</translation>
    </message>
    <message>
        <source>SAG%1 %2: %3 m</source>
        <translation>SAG%1 %2: %3 m</translation>
    </message>
</context>
<context>
    <name>leme::views::ConsolePanel</name>
    <message>
        <source>error: %1</source>
        <translation>error: %1</translation>
    </message>
    <message>
        <source>error: no scenario is open</source>
        <translation>error: no scenario is open</translation>
    </message>
    <message>
        <source>ok</source>
        <translation>ok</translation>
    </message>
    <message>
        <source>ok: %1</source>
        <translation>ok: %1</translation>
    </message>
    <message>
        <source>refused: %1</source>
        <translation>refused: %1</translation>
    </message>
    <message>
        <source>set|force|unforce|trigger|link|unlink|reschedule …   (help)</source>
        <translation>set|force|unforce|trigger|link|unlink|reschedule …   (help)</translation>
    </message>
    <message>
        <source>Commands, as in a steering journal without the time column:
  set PATH VALUE      change a value (PATH[i] for one element)
  force PATH VALUE    hold a value until unforced
  unforce PATH        give the field back to its model
  trigger PATH        run an entry point once
  link FROM -&gt; TO     wire an output to an input (X[i] for one element)
  unlink TO           remove the links into an input
  reschedule TASK PERIOD [OFFSET]   run a task every PERIOD seconds
  clear               empty this console
Values: true/false, numbers, [a,b,c], enum names.</source>
        <translation>Commands, as in a steering journal without the time column:
  set PATH VALUE      change a value (PATH[i] for one element)
  force PATH VALUE    hold a value until unforced
  unforce PATH        give the field back to its model
  trigger PATH        run an entry point once
  link FROM -&gt; TO     wire an output to an input (X[i] for one element)
  unlink TO           remove the links into an input
  reschedule TASK PERIOD [OFFSET]   run a task every PERIOD seconds
  clear               empty this console
Values: true/false, numbers, [a,b,c], enum names.</translation>
    </message>
</context>
<context>
    <name>leme::views::EventLogModel</name>
    <message>
        <source>info</source>
        <translation>info</translation>
    </message>
    <message>
        <source>warning</source>
        <translation>warning</translation>
    </message>
    <message>
        <source>error</source>
        <translation>error</translation>
    </message>
    <message>
        <source>event</source>
        <translation>event</translation>
    </message>
    <message>
        <source>debug</source>
        <translation>debug</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>Time (s)</translation>
    </message>
    <message>
        <source>Level</source>
        <translation>Level</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>Source</translation>
    </message>
    <message>
        <source>Message</source>
        <translation>Message</translation>
    </message>
</context>
<context>
    <name>leme::views::EventLogPanel</name>
    <message>
        <source>Filter by text</source>
        <translation>Filter by text</translation>
    </message>
    <message>
        <source>Follow</source>
        <translation>Follow</translation>
    </message>
    <message>
        <source>Keep the newest message in view</source>
        <translation>Keep the newest message in view</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>Clear</translation>
    </message>
    <message>
        <source>Export…</source>
        <translation>Export…</translation>
    </message>
    <message>
        <source>Export log</source>
        <translation>Export log</translation>
    </message>
    <message>
        <source>Text files (*.txt *.log)</source>
        <translation>Text files (*.txt *.log)</translation>
    </message>
    <message>
        <source>Cannot write %1: %2</source>
        <translation>Cannot write %1: %2</translation>
    </message>
</context>
<context>
    <name>leme::views::FrameSurface</name>
    <message>
        <source>No OpenGL: the 3D view is not available.</source>
        <translation>No OpenGL: the 3D view is not available.</translation>
    </message>
</context>
<context>
    <name>leme::views::ModelTreeModel</name>
    <message>
        <source>input</source>
        <translation>input</translation>
    </message>
    <message>
        <source>output</source>
        <translation>output</translation>
    </message>
    <message>
        <source>parameter</source>
        <translation>parameter</translation>
    </message>
    <message>
        <source>entry point</source>
        <translation>entry point</translation>
    </message>
    <message>
        <source>forced</source>
        <translation>forced</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Value</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Unit</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>Kind</translation>
    </message>
    <message>
        <source>Forced</source>
        <translation>Forced</translation>
    </message>
    <message>
        <source>%1: not a value: %2</source>
        <translation>%1: not a value: %2</translation>
    </message>
    <message>
        <source>Depends on: %1</source>
        <translation>Depends on: %1</translation>
    </message>
    <message>
        <source>Affects (%1 in all): %2</source>
        <translation>Affects (%1 in all): %2</translation>
    </message>
</context>
<context>
    <name>leme::views::ModelTreePanel</name>
    <message>
        <source>Filter by name</source>
        <translation>Filter by name</translation>
    </message>
    <message>
        <source>Set value…</source>
        <translation>Set value…</translation>
    </message>
    <message>
        <source>Force…</source>
        <translation>Force…</translation>
    </message>
    <message>
        <source>Unforce</source>
        <translation>Unforce</translation>
    </message>
    <message>
        <source>Plot</source>
        <translation>Plot</translation>
    </message>
    <message>
        <source>Trigger</source>
        <translation>Trigger</translation>
    </message>
    <message>
        <source>Copy path</source>
        <translation>Copy path</translation>
    </message>
    <message>
        <source>Force %1</source>
        <translation>Force %1</translation>
    </message>
    <message>
        <source>Set %1</source>
        <translation>Set %1</translation>
    </message>
    <message>
        <source>Value:</source>
        <translation>Value:</translation>
    </message>
    <message>
        <source>Dependencies…</source>
        <translation>Dependencies…</translation>
    </message>
    <message>
        <source>(nothing)</source>
        <translation>(nothing)</translation>
    </message>
    <message>
        <source>Depends on:
  %1

Affects, directly or through links:
  %2</source>
        <translation>Depends on:
  %1

Affects, directly or through links:
  %2</translation>
    </message>
    <message>
        <source>Dependencies of %1</source>
        <translation>Dependencies of %1</translation>
    </message>
    <message>
        <source>Link from…</source>
        <translation>Link from…</translation>
    </message>
    <message>
        <source>Link into %1</source>
        <translation>Link into %1</translation>
    </message>
    <message>
        <source>Output (Instance.Field, or Instance.Field[i] for one element):</source>
        <translation>Output (Instance.Field, or Instance.Field[i] for one element):</translation>
    </message>
    <message>
        <source>Unlink</source>
        <translation>Unlink</translation>
    </message>
    <message>
        <source>Bind a widget…</source>
        <translation>Bind a widget…</translation>
    </message>
    <message>
        <source>Add a breakpoint…</source>
        <translation>Add a breakpoint…</translation>
    </message>
</context>
<context>
    <name>leme::views::OrbitView</name>
    <message>
        <source>Albedo layer drawn on the Earth</source>
        <translation>Albedo layer drawn on the Earth</translation>
    </message>
    <message>
        <source>No albedo layer</source>
        <translation>No albedo layer</translation>
    </message>
    <message>
        <source>Reflectivity</source>
        <translation>Reflectivity</translation>
    </message>
    <message>
        <source>Simulated albedo</source>
        <translation>Simulated albedo</translation>
    </message>
    <message>
        <source>Cells the spacecraft sees</source>
        <translation>Cells the spacecraft sees</translation>
    </message>
    <message>
        <source>Cells CSS%1 sees</source>
        <translation>Cells CSS%1 sees</translation>
    </message>
    <message>
        <source>Opacity of the albedo layer</source>
        <translation>Opacity of the albedo layer</translation>
    </message>
    <message>
        <source> %</source>
        <translation> %</translation>
    </message>
</context>
<context>
    <name>leme::views::PanelEditor</name>
    <message>
        <source>offset</source>
        <translation>offset</translation>
    </message>
    <message>
        <source>width</source>
        <translation>width</translation>
    </message>
    <message>
        <source>height</source>
        <translation>height</translation>
    </message>
</context>
<context>
    <name>leme::views::Scene3DWidget</name>
    <message>
        <source>Reset view</source>
        <translation>Reset view</translation>
    </message>
    <message>
        <source>Screenshot…</source>
        <translation>Screenshot…</translation>
    </message>
    <message>
        <source>Save the view</source>
        <translation>Save the view</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>PNG images (*.png)</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>Saved %1</translation>
    </message>
    <message>
        <source>Cannot save %1</source>
        <translation>Cannot save %1</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Steer a running spacecraft simulation.</source>
        <translation>Steer a running spacecraft simulation.</translation>
    </message>
    <message>
        <source>Simulated seconds to run (AFAP) before the screenshot.</source>
        <translation>Simulated seconds to run (AFAP) before the screenshot.</translation>
    </message>
    <message>
        <source>Scenario folder, .leme file or session folder (default: the baseline).</source>
        <translation>Scenario folder, .leme file or session folder (default: the baseline).</translation>
    </message>
    <message>
        <source>Open the attitude and orbit docks (closed by default: without a GPU they are drawn in software).</source>
        <translation>Open the attitude and orbit docks (closed by default: without a GPU they are drawn in software).</translation>
    </message>
    <message>
        <source>Grab the whole window to FILE and quit (with the scenario's own layout, as a new user sees it).</source>
        <translation>Grab the whole window to FILE and quit (with the scenario's own layout, as a new user sees it).</translation>
    </message>
    <message>
        <source>Replay the steering journal FILE on the scenario once it is open (checked whole first, as leme-cli run --journal does).</source>
        <translation>Replay the steering journal FILE on the scenario once it is open (checked whole first, as leme-cli run --journal does).</translation>
    </message>
</context>
</TS>
