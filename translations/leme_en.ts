<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US">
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
        <source>&amp;Bind widget…</source>
        <translation>&amp;Bind widget…</translation>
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
        <source>the widget %1 cannot be bound yet</source>
        <translation>the widget %1 cannot be bound yet</translation>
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
</context>
<context>
    <name>leme::gui::panels::BreakpointsDialog</name>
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
    <name>leme::gui::panels::PlotPanel</name>
    <message>
        <source>Time (s)</source>
        <translation>Time (s)</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pause</translation>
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
        <source>Plot a field from the model tree's context menu</source>
        <translation>Plot a field from the model tree's context menu</translation>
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
    <name>leme::gui::panels::SchedulerPanel</name>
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
</context>
<context>
    <name>leme::gui::panels::SerialObcPanel</name>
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
</context>
<context>
    <name>leme::gui::panels::WorkbenchPanels</name>
    <message>
        <source>Attitude</source>
        <translation>Attitude</translation>
    </message>
    <message>
        <source>Orbit</source>
        <translation>Orbit</translation>
    </message>
    <message>
        <source>Plots</source>
        <translation>Plots</translation>
    </message>
    <message>
        <source>Scheduler</source>
        <translation>Scheduler</translation>
    </message>
    <message>
        <source>&amp;Breakpoints…</source>
        <translation>&amp;Breakpoints…</translation>
    </message>
    <message>
        <source>No OpenGL: the 3D view is not available.</source>
        <translation>No OpenGL: the 3D view is not available.</translation>
    </message>
    <message>
        <source>Serial OBC</source>
        <translation>Serial OBC</translation>
    </message>
</context>
<context>
    <name>leme::views::ConsolePanel</name>
    <message>
        <source>set|force|unforce|trigger PATH [VALUE]   (help)</source>
        <translation>set|force|unforce|trigger PATH [VALUE]   (help)</translation>
    </message>
    <message>
        <source>Commands, as in a steering journal without the time column:
  set PATH VALUE      change a value (PATH[i] for one element)
  force PATH VALUE    hold a value until unforced
  unforce PATH        give the field back to its model
  trigger PATH        run an entry point once
  clear               empty this console
Values: true/false, numbers, [a,b,c], enum names.</source>
        <translation>Commands, as in a steering journal without the time column:
  set PATH VALUE      change a value (PATH[i] for one element)
  force PATH VALUE    hold a value until unforced
  unforce PATH        give the field back to its model
  trigger PATH        run an entry point once
  clear               empty this console
Values: true/false, numbers, [a,b,c], enum names.</translation>
    </message>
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
</context>
<context>
    <name>main</name>
    <message>
        <source>Steer a running spacecraft simulation.</source>
        <translation>Steer a running spacecraft simulation.</translation>
    </message>
    <message>
        <source>Scenario folder or .leme file (default: the baseline).</source>
        <translation>Scenario folder or .leme file (default: the baseline).</translation>
    </message>
    <message>
        <source>Grab the whole window to FILE and quit.</source>
        <translation>Grab the whole window to FILE and quit.</translation>
    </message>
    <message>
        <source>Simulated seconds to run (AFAP) before the screenshot.</source>
        <translation>Simulated seconds to run (AFAP) before the screenshot.</translation>
    </message>
</context>
</TS>
