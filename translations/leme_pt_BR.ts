<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="pt_BR">
<context>
    <name>LayoutStore</name>
    <message>
        <source>cannot write %1</source>
        <translation>não foi possível gravar %1</translation>
    </message>
</context>
<context>
    <name>MeshLoader</name>
    <message>
        <source>Cannot read the mesh %1: no such file</source>
        <translation>Não foi possível ler a malha %1: arquivo inexistente</translation>
    </message>
    <message>
        <source>Cannot read the mesh %1: %2</source>
        <translation>Não foi possível ler a malha %1: %2</translation>
    </message>
    <message>
        <source>Cannot read the mesh %1: it holds no triangles</source>
        <translation>Não foi possível ler a malha %1: ela não contém triângulos</translation>
    </message>
    <message>
        <source>its glb header asks for more bytes than the %1 it holds</source>
        <translation>seu cabeçalho glb pede mais bytes do que os %1 que contém</translation>
    </message>
</context>
<context>
    <name>ViewInputs</name>
    <message>
        <source>attitude quaternion, J2000 to body</source>
        <translation>quatérnion de atitude, J2000 para o corpo</translation>
    </message>
    <message>
        <source>Sun direction, body frame</source>
        <translation>direção do Sol, referencial do corpo</translation>
    </message>
    <message>
        <source>determined Sun direction, body frame</source>
        <translation>direção do Sol determinada, referencial do corpo</translation>
    </message>
    <message>
        <source>spacecraft position, J2000</source>
        <translation>posição do satélite, J2000</translation>
    </message>
    <message>
        <source>Sun direction, J2000</source>
        <translation>direção do Sol, J2000</translation>
    </message>
    <message>
        <source>wing 1 angle</source>
        <translation>ângulo da asa 1</translation>
    </message>
    <message>
        <source>wing 1 offset</source>
        <translation>afastamento da asa 1</translation>
    </message>
    <message>
        <source>wing 1 width</source>
        <translation>largura da asa 1</translation>
    </message>
    <message>
        <source>wing 1 height</source>
        <translation>altura da asa 1</translation>
    </message>
    <message>
        <source>wing 1 side</source>
        <translation>lado da asa 1</translation>
    </message>
    <message>
        <source>wing 2 angle</source>
        <translation>ângulo da asa 2</translation>
    </message>
    <message>
        <source>wing 2 offset</source>
        <translation>afastamento da asa 2</translation>
    </message>
    <message>
        <source>wing 2 width</source>
        <translation>largura da asa 2</translation>
    </message>
    <message>
        <source>wing 2 height</source>
        <translation>altura da asa 2</translation>
    </message>
    <message>
        <source>wing 2 side</source>
        <translation>lado da asa 2</translation>
    </message>
    <message>
        <source>no field %1</source>
        <translation>não há o campo %1</translation>
    </message>
    <message>
        <source>%1 has %2 elements, %3 needed</source>
        <translation>%1 tem %2 elementos, %3 necessários</translation>
    </message>
    <message>
        <source>coarse Sun sensors (prefix of CSS1..CSS8)</source>
        <translation>sensores solares grosseiros (prefixo de CSS1..CSS8)</translation>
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
        <translation>Histórico</translation>
    </message>
</context>
<context>
    <name>leme::gui::HistoryPanel</name>
    <message>
        <source>Node</source>
        <translation>Nó</translation>
    </message>
    <message>
        <source>Title</source>
        <translation>Título</translation>
    </message>
    <message>
        <source>Span (s)</source>
        <translation>Intervalo (s)</translation>
    </message>
    <message>
        <source>Horizon</source>
        <translation>Horizonte</translation>
    </message>
    <message>
        <source>Go to the start of the node</source>
        <translation>Ir ao início do nó</translation>
    </message>
    <message>
        <source>Previous recorded frame</source>
        <translation>Quadro gravado anterior</translation>
    </message>
    <message>
        <source>Play backward</source>
        <translation>Reproduzir para trás</translation>
    </message>
    <message>
        <source>Pause the playback</source>
        <translation>Pausar a reprodução</translation>
    </message>
    <message>
        <source>Play forward</source>
        <translation>Reproduzir para a frente</translation>
    </message>
    <message>
        <source>Next recorded frame</source>
        <translation>Próximo quadro gravado</translation>
    </message>
    <message>
        <source>Go to the end of the node</source>
        <translation>Ir ao fim do nó</translation>
    </message>
    <message>
        <source>Jump to a time of the node's history</source>
        <translation>Saltar para um instante da história do nó</translation>
    </message>
    <message>
        <source>Playback acceleration: simulated seconds per wall second</source>
        <translation>Aceleração da reprodução: segundos simulados por segundo de relógio</translation>
    </message>
    <message>
        <source>Branch here</source>
        <translation>Ramificar aqui</translation>
    </message>
    <message>
        <source>Create a child node at the playback time and continue live from there</source>
        <translation>Criar um nó filho no instante da reprodução e continuar ao vivo a partir dele</translation>
    </message>
    <message>
        <source>Notes on this node: what was tried, what was seen</source>
        <translation>Notas sobre este nó: o que foi tentado, o que foi visto</translation>
    </message>
    <message>
        <source>Save note</source>
        <translation>Salvar nota</translation>
    </message>
    <message>
        <source>Speed:</source>
        <translation>Velocidade:</translation>
    </message>
    <message>
        <source>Title:</source>
        <translation>Título:</translation>
    </message>
    <message>
        <source>Note:</source>
        <translation>Nota:</translation>
    </message>
    <message>
        <source>%1 – %2</source>
        <translation>%1 – %2</translation>
    </message>
    <message>
        <source>No session. File &gt; Record session… records the run; File &gt; Open session… opens a recorded one.</source>
        <translation>Nenhuma sessão. Arquivo &gt; Gravar sessão… grava a execução; Arquivo &gt; Abrir sessão… abre uma gravada.</translation>
    </message>
    <message>
        <source>Session %1</source>
        <translation>Sessão %1</translation>
    </message>
    <message>
        <source>Recording node %1 into %2: the run is live.</source>
        <translation>Gravando o nó %1 em %2: a execução está ao vivo.</translation>
    </message>
    <message>
        <source>Playing back node %1 of %2: the views show the recording.</source>
        <translation>Reproduzindo o nó %1 de %2: as vistas mostram a gravação.</translation>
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
        <translation>&amp;Abrir cenário…</translation>
    </message>
    <message>
        <source>&amp;Store snapshot…</source>
        <translation>&amp;Gravar instantâneo…</translation>
    </message>
    <message>
        <source>&amp;Restore snapshot…</source>
        <translation>&amp;Restaurar instantâneo…</translation>
    </message>
    <message>
        <source>&amp;Run</source>
        <translation>&amp;Executar</translation>
    </message>
    <message>
        <source>Run or hold the simulation (Space)</source>
        <translation>Executar ou suspender a simulação (Espaço)</translation>
    </message>
    <message>
        <source>S&amp;tep</source>
        <translation>&amp;Passo</translation>
    </message>
    <message>
        <source>Run the next scheduled instant, then hold (.)</source>
        <translation>Executar o próximo instante agendado e suspender (.)</translation>
    </message>
    <message>
        <source>As fast as possible</source>
        <translation>O mais rápido possível</translation>
    </message>
    <message>
        <source>Real time</source>
        <translation>Tempo real</translation>
    </message>
    <message>
        <source>Accelerated</source>
        <translation>Acelerado</translation>
    </message>
    <message>
        <source>Acceleration factor: simulated seconds per wall second</source>
        <translation>Fator de aceleração: segundos simulados por segundo real</translation>
    </message>
    <message>
        <source>Event log</source>
        <translation>Registro de eventos</translation>
    </message>
    <message>
        <source>Console</source>
        <translation>Console</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Arquivo</translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation>Abrir &amp;recente</translation>
    </message>
    <message>
        <source>&amp;Export log…</source>
        <translation>&amp;Exportar registro…</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Sair</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Editar</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Desfazer</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Refazer</translation>
    </message>
    <message>
        <source>&amp;Find field</source>
        <translation>&amp;Localizar campo</translation>
    </message>
    <message>
        <source>&amp;Simulation</source>
        <translation>&amp;Simulação</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Exibir</translation>
    </message>
    <message>
        <source>Reset &amp;layout</source>
        <translation>Restaurar &amp;disposição</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Idioma</translation>
    </message>
    <message>
        <source>System</source>
        <translation>Sistema</translation>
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
        <translation>A&amp;juda</translation>
    </message>
    <message>
        <source>&amp;About Leme</source>
        <translation>&amp;Sobre o Leme</translation>
    </message>
    <message>
        <source>About Leme</source>
        <translation>Sobre o Leme</translation>
    </message>
    <message>
        <source>&lt;b&gt;Leme&lt;/b&gt; — a workbench to steer a running spacecraft simulation by hand, after the steering facility of Hoffmann's INPE thesis (2014).</source>
        <translation>&lt;b&gt;Leme&lt;/b&gt; — uma bancada para conduzir à mão uma simulação de satélite em execução, segundo a infraestrutura de condução da tese de Hoffmann no INPE (2014).</translation>
    </message>
    <message>
        <source>Simulation</source>
        <translation>Simulação</translation>
    </message>
    <message>
        <source>Pace:</source>
        <translation>Ritmo:</translation>
    </message>
    <message>
        <source>Open scenario</source>
        <translation>Abrir cenário</translation>
    </message>
    <message>
        <source>Leme scenarios (*.leme)</source>
        <translation>Cenários do Leme (*.leme)</translation>
    </message>
    <message>
        <source>%1 — Leme</source>
        <translation>%1 — Leme</translation>
    </message>
    <message>
        <source>Loading %1…</source>
        <translation>Carregando %1…</translation>
    </message>
    <message>
        <source>Could not load %1</source>
        <translation>Não foi possível carregar %1</translation>
    </message>
    <message>
        <source>The scenario %1 could not be loaded.</source>
        <translation>O cenário %1 não pôde ser carregado.</translation>
    </message>
    <message>
        <source>Loaded %1: %2 fields</source>
        <translation>%1 carregado: %2 campos</translation>
    </message>
    <message>
        <source>Breakpoint: %1</source>
        <translation>Ponto de parada: %1</translation>
    </message>
    <message>
        <source>&amp;Hold</source>
        <translation>&amp;Suspender</translation>
    </message>
    <message>
        <source>Store snapshot</source>
        <translation>Gravar instantâneo</translation>
    </message>
    <message>
        <source>Leme snapshots (*.lsnap)</source>
        <translation>Instantâneos do Leme (*.lsnap)</translation>
    </message>
    <message>
        <source>Storing snapshot…</source>
        <translation>Gravando instantâneo…</translation>
    </message>
    <message>
        <source>Snapshot stored in %1</source>
        <translation>Instantâneo gravado em %1</translation>
    </message>
    <message>
        <source>Restore snapshot</source>
        <translation>Restaurar instantâneo</translation>
    </message>
    <message>
        <source>Leme snapshots (*.lsnap);;All files (*)</source>
        <translation>Instantâneos do Leme (*.lsnap);;Todos os arquivos (*)</translation>
    </message>
    <message>
        <source>Restoring snapshot…</source>
        <translation>Restaurando instantâneo…</translation>
    </message>
    <message>
        <source>Snapshot restored from %1</source>
        <translation>Instantâneo restaurado de %1</translation>
    </message>
    <message>
        <source>Applied</source>
        <translation>Aplicado</translation>
    </message>
    <message>
        <source>Applied: %1</source>
        <translation>Aplicado: %1</translation>
    </message>
    <message>
        <source>Refused: %1</source>
        <translation>Recusado: %1</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>Idioma</translation>
    </message>
    <message>
        <source>The language changes the next time Leme starts.</source>
        <translation>O idioma muda na próxima vez que o Leme for iniciado.</translation>
    </message>
    <message>
        <source>Open &amp;session…</source>
        <translation>Abrir &amp;sessão…</translation>
    </message>
    <message>
        <source>Open a recorded session folder: its history tree and playback</source>
        <translation>Abrir a pasta de uma sessão gravada: sua árvore de histórico e reprodução</translation>
    </message>
    <message>
        <source>Record s&amp;ession…</source>
        <translation>Gravar s&amp;essão…</translation>
    </message>
    <message>
        <source>Record the run from now on into a session folder (history tree, playback, branches)</source>
        <translation>Gravar a execução a partir de agora numa pasta de sessão (árvore de histórico, reprodução, ramos)</translation>
    </message>
    <message>
        <source>Could not open the session: %1</source>
        <translation>Não foi possível abrir a sessão: %1</translation>
    </message>
    <message>
        <source>Open session</source>
        <translation>Abrir sessão</translation>
    </message>
    <message>
        <source>The session could not be opened: %1</source>
        <translation>A sessão não pôde ser aberta: %1</translation>
    </message>
    <message>
        <source>Session: %1</source>
        <translation>Sessão: %1</translation>
    </message>
    <message>
        <source>&amp;Save layout as scenario default</source>
        <translation>&amp;Salvar o leiaute como padrão do cenário</translation>
    </message>
    <message>
        <source>Write the panels, plots and bound widgets into the scenario's workbench.ini, for whoever opens it next</source>
        <translation>Gravar os painéis, gráficos e widgets vinculados no workbench.ini do cenário, para quem o abrir depois</translation>
    </message>
    <message>
        <source>Layout saved in %1</source>
        <translation>Leiaute salvo em %1</translation>
    </message>
    <message>
        <source>Save layout</source>
        <translation>Salvar leiaute</translation>
    </message>
    <message>
        <source>Back to the scenario's default layout, or Leme's</source>
        <translation>Voltar ao leiaute padrão do cenário, ou ao do Leme</translation>
    </message>
    <message>
        <source>Open session folder</source>
        <translation>Abrir pasta de sessão</translation>
    </message>
    <message>
        <source>%1 is not a session folder (it has no session.txt).</source>
        <translation>%1 não é uma pasta de sessão (não tem session.txt).</translation>
    </message>
    <message>
        <source>Record session into a new folder</source>
        <translation>Gravar a sessão numa nova pasta</translation>
    </message>
    <message>
        <source>Record session</source>
        <translation>Gravar sessão</translation>
    </message>
    <message>
        <source>Title of the first node:</source>
        <translation>Título do primeiro nó:</translation>
    </message>
    <message>
        <source>run</source>
        <translation>execução</translation>
    </message>
    <message>
        <source>Quit Leme</source>
        <translation>Sair do Leme</translation>
    </message>
    <message>
        <source>The note on this session's node is not saved.</source>
        <translation>A nota do nó desta sessão não foi salva.</translation>
    </message>
    <message>
        <source>Steering during playback</source>
        <translation>Intervenção durante a reprodução</translation>
    </message>
    <message>
        <source>Branch here</source>
        <translation>Ramificar aqui</translation>
    </message>
    <message>
        <source>Replay &amp;journal…</source>
        <translation>Reproduzir &amp;diário…</translation>
    </message>
    <message>
        <source>Schedule the commands of a journal file on this run (checked whole first)</source>
        <translation>Agenda os comandos de um arquivo de diário nesta execução (verificado por inteiro antes)</translation>
    </message>
    <message>
        <source>Replay journal</source>
        <translation>Reproduzir diário</translation>
    </message>
    <message>
        <source>Leme journals (*.journal);;All files (*)</source>
        <translation>Diários do Leme (*.journal);;Todos os arquivos (*)</translation>
    </message>
    <message>
        <source>Journal %1 scheduled</source>
        <translation>Diário %1 agendado</translation>
    </message>
    <message>
        <source>The journal %1 was not scheduled; nothing of it was applied.</source>
        <translation>O diário %1 não foi agendado; nada dele foi aplicado.</translation>
    </message>
    <message>
        <source>%1 is not a scenario: a scenario is a folder holding scenario.leme, or a .leme file</source>
        <translation>%1 não é um cenário: um cenário é uma pasta que contém scenario.leme, ou um arquivo .leme</translation>
    </message>
    <message>
        <source>The journal %1 was not scheduled: %2</source>
        <translation>O diário %1 não foi agendado: %2</translation>
    </message>
    <message>
        <source>a snapshot is not restored while a recorded session plays back: use Branch here first</source>
        <translation>um instantâneo não é restaurado enquanto uma sessão gravada é reproduzida: use antes Ramificar aqui</translation>
    </message>
    <message>
        <source>a snapshot is not restored while a session records: its node would go back in time</source>
        <translation>um instantâneo não é restaurado enquanto uma sessão grava: seu nó voltaria no tempo</translation>
    </message>
    <message>
        <source>a journal is not replayed while a recorded session plays back: use Branch here first</source>
        <translation>um diário não é reproduzido enquanto uma sessão gravada é reproduzida: use antes Ramificar aqui</translation>
    </message>
</context>
<context>
    <name>leme::gui::SessionController</name>
    <message>
        <source>Open a scenario first.</source>
        <translation>Abra um cenário primeiro.</translation>
    </message>
    <message>
        <source>Branch from the playback to record live.</source>
        <translation>Ramifique a partir da reprodução para gravar ao vivo.</translation>
    </message>
    <message>
        <source>its scenario could not be loaded</source>
        <translation>seu cenário não pôde ser carregado</translation>
    </message>
    <message>
        <source>the scenario %1 has changed since this session was recorded (models, fields or tasks differ)</source>
        <translation>o cenário %1 mudou desde que esta sessão foi gravada (modelos, campos ou tarefas diferem)</translation>
    </message>
    <message>
        <source>Choose a node and a time first.</source>
        <translation>Escolha um nó e um instante primeiro.</translation>
    </message>
    <message>
        <source>The branch failed: %1</source>
        <translation>A ramificação falhou: %1</translation>
    </message>
    <message>
        <source>Opening node %1 of the session…</source>
        <translation>Abrindo o nó %1 da sessão…</translation>
    </message>
    <message>
        <source>A title is one line of text, without control characters.</source>
        <translation>Um título é uma linha de texto, sem caracteres de controle.</translation>
    </message>
</context>
<context>
    <name>leme::gui::SimulationStatus</name>
    <message>
        <source>no scenario</source>
        <translation>sem cenário</translation>
    </message>
    <message>
        <source>loading</source>
        <translation>carregando</translation>
    </message>
    <message>
        <source>held</source>
        <translation>suspensa</translation>
    </message>
    <message>
        <source>running</source>
        <translation>executando</translation>
    </message>
    <message>
        <source>storing</source>
        <translation>gravando</translation>
    </message>
    <message>
        <source>restoring</source>
        <translation>restaurando</translation>
    </message>
    <message>
        <source>exited</source>
        <translation>encerrada</translation>
    </message>
    <message>
        <source>as fast as possible</source>
        <translation>o mais rápido possível</translation>
    </message>
    <message>
        <source>real time</source>
        <translation>tempo real</translation>
    </message>
    <message>
        <source>accelerated ×%1</source>
        <translation>acelerada ×%1</translation>
    </message>
    <message>
        <source>Simulation time, and the epoch time in UTC</source>
        <translation>Tempo de simulação e o tempo de época em UTC</translation>
    </message>
    <message>
        <source>What the simulation is doing, and its pace</source>
        <translation>O que a simulação está fazendo, e seu ritmo</translation>
    </message>
    <message>
        <source>Speed achieved over the last second</source>
        <translation>Velocidade alcançada no último segundo</translation>
    </message>
    <message>
        <source>Instants that started late in real time</source>
        <translation>Instantes que começaram atrasados em tempo real</translation>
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
        <translation>atrasos: 0</translation>
    </message>
    <message>
        <source>t = %1 s  |  %2</source>
        <translation>t = %1 s  |  %2</translation>
    </message>
    <message>
        <source>overruns: %1</source>
        <translation>atrasos: %1</translation>
    </message>
    <message>
        <source>× %1 real time</source>
        <translation>× %1 tempo real</translation>
    </message>
    <message>
        <source>× 0 real time</source>
        <translation>× 0 tempo real</translation>
    </message>
</context>
<context>
    <name>leme::gui::SimulationWorker</name>
    <message>
        <source>the simulation was closed</source>
        <translation>a simulação foi fechada</translation>
    </message>
    <message>
        <source>no scenario is open</source>
        <translation>nenhum cenário está aberto</translation>
    </message>
</context>
<context>
    <name>leme::gui::SteeringController</name>
    <message>
        <source>Steering is off while a recorded session plays back: use Branch here to steer from this moment</source>
        <translation>Não há intervenção enquanto uma sessão gravada é reproduzida: use Ramificar aqui para intervir a partir deste instante</translation>
    </message>
</context>
<context>
    <name>leme::gui::binding::BindingManager</name>
    <message>
        <source>Bind widget</source>
        <translation>Vincular widget</translation>
    </message>
    <message>
        <source>The widget could not be bound: %1</source>
        <translation>Não foi possível vincular o widget: %1</translation>
    </message>
    <message>
        <source>%1 — %2%3</source>
        <translation>%1 — %2%3</translation>
    </message>
    <message>
        <source> (force)</source>
        <translation> (forçado)</translation>
    </message>
    <message>
        <source>[bindings]: %1 on %2 not restored: %3</source>
        <translation>[bindings]: %1 em %2 não restaurado: %3</translation>
    </message>
</context>
<context>
    <name>leme::gui::binding::BindingsFeature</name>
    <message>
        <source>&amp;Bind widget…</source>
        <translation>&amp;Vincular widget…</translation>
    </message>
    <message>
        <source>&amp;Bound widgets</source>
        <translation>&amp;Widgets vinculados</translation>
    </message>
</context>
<context>
    <name>leme::gui::binding::FieldBinding</name>
    <message>
        <source>no scenario is loaded</source>
        <translation>nenhum cenário está carregado</translation>
    </message>
    <message>
        <source>no field %1</source>
        <translation>não há o campo %1</translation>
    </message>
    <message>
        <source>the field %1 is not in the frames</source>
        <translation>o campo %1 não está nos quadros</translation>
    </message>
    <message>
        <source>%1 steers one field; %2 is a model</source>
        <translation>%1 controla um campo; %2 é um modelo</translation>
    </message>
    <message>
        <source>%1: the %2 of %3 could be any of %4</source>
        <translation>%1: o %2 de %3 pode ser qualquer um de %4</translation>
    </message>
    <message>
        <source>%1 needs a field %2 (or ending in _%2) in %3</source>
        <translation>%1 precisa de um campo %2 (ou terminado em _%2) em %3</translation>
    </message>
    <message>
        <source> or </source>
        <translation> ou </translation>
    </message>
    <message>
        <source>%1: %2 %3</source>
        <translation>%1: %2 %3</translation>
    </message>
    <message>
        <source>no widget type '%1'</source>
        <translation>não há o tipo de widget '%1'</translation>
    </message>
    <message>
        <source>a binding to the fields of %1 takes no scale, bias, limits or threshold</source>
        <translation>um vínculo aos campos de %1 não aceita escala, deslocamento, limites nem limiar</translation>
    </message>
    <message>
        <source>no entry point %1 to trigger</source>
        <translation>não há o ponto de entrada %1 a disparar</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1: %2, then %3</source>
        <translation>%1: %2, depois %3</translation>
    </message>
    <message>
        <source>the widget %1 cannot be bound: it declares no USER property (the steering contract of widgets/steering_value.h)</source>
        <translation>o widget %1 não pode ser vinculado: não declara uma propriedade USER (o contrato de controle de widgets/steering_value.h)</translation>
    </message>
    <message>
        <source>the widget %1 cannot be bound: its USER property %2 is a %3, not a QList&lt;double&gt;</source>
        <translation>o widget %1 não pode ser vinculado: sua propriedade USER %2 é um %3, não um QList&lt;double&gt;</translation>
    </message>
    <message>
        <source>the widget %1 cannot be bound: its USER property %2 needs READ, WRITE and NOTIFY</source>
        <translation>o widget %1 não pode ser vinculado: sua propriedade USER %2 precisa de READ, WRITE e NOTIFY</translation>
    </message>
    <message>
        <source>the widget %1 steers %2 numbers, %3 has %4</source>
        <translation>o widget %1 controla %2 números, %3 tem %4</translation>
    </message>
    <message>
        <source>the widget %1 cannot be bound: its dragging property is not a readable bool</source>
        <translation>o widget %1 não pode ser vinculado: sua propriedade dragging não é um bool legível</translation>
    </message>
    <message>
        <source>the adapter's scale, bias, limits and threshold must be numbers</source>
        <translation>a escala, o viés, os limites e o limiar do adaptador devem ser números</translation>
    </message>
    <message>
        <source>the adapter's scale cannot be 0</source>
        <translation>a escala do adaptador não pode ser 0</translation>
    </message>
    <message>
        <source>the adapter's minimum is above its maximum</source>
        <translation>o mínimo do adaptador está acima do seu máximo</translation>
    </message>
    <message>
        <source>the adapter's threshold cannot be negative</source>
        <translation>o limiar do adaptador não pode ser negativo</translation>
    </message>
</context>
<context>
    <name>leme::gui::binding::LinkageDialog</name>
    <message>
        <source>Bind widget</source>
        <translation>Vincular widget</translation>
    </message>
    <message>
        <source>Search fields</source>
        <translation>Buscar campos</translation>
    </message>
    <message>
        <source>Set</source>
        <translation>Atribuir</translation>
    </message>
    <message>
        <source>Force</source>
        <translation>Forçar</translation>
    </message>
    <message>
        <source>Through a steering adapter</source>
        <translation>Por um adaptador de controle</translation>
    </message>
    <message>
        <source>Minimum</source>
        <translation>Mínimo</translation>
    </message>
    <message>
        <source>Maximum</source>
        <translation>Máximo</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(nenhum)</translation>
    </message>
    <message>
        <source>Scale</source>
        <translation>Escala</translation>
    </message>
    <message>
        <source>Bias</source>
        <translation>Deslocamento</translation>
    </message>
    <message>
        <source>Threshold</source>
        <translation>Limiar</translation>
    </message>
    <message>
        <source>Trigger</source>
        <translation>Disparar</translation>
    </message>
    <message>
        <source>Widget</source>
        <translation>Widget</translation>
    </message>
    <message>
        <source>Command</source>
        <translation>Comando</translation>
    </message>
    <message>
        <source>Field</source>
        <translation>Campo</translation>
    </message>
    <message>
        <source>Choose a field to steer.</source>
        <translation>Escolha um campo a controlar.</translation>
    </message>
    <message>
        <source>%1 (%2, %3): no widget can steer this field.</source>
        <translation>%1 (%2, %3): nenhum widget pode controlar este campo.</translation>
    </message>
    <message>
        <source>Fields for any widget</source>
        <translation>Campos para qualquer widget</translation>
    </message>
    <message>
        <source>Fields a %1 can steer</source>
        <translation>Campos que um %1 pode controlar</translation>
    </message>
    <message>
        <source>%1 (model): %2</source>
        <translation>%1 (modelo): %2</translation>
    </message>
    <message>
        <source>%1 (model): %2, then %3</source>
        <translation>%1 (modelo): %2, depois %3</translation>
    </message>
</context>
<context>
    <name>leme::gui::breakpoints::BreakpointsDialog</name>
    <message>
        <source>Breakpoints</source>
        <translation>Pontos de parada</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Nome</translation>
    </message>
    <message>
        <source>Rules</source>
        <translation>Regras</translation>
    </message>
    <message>
        <source>Mode</source>
        <translation>Modo</translation>
    </message>
    <message>
        <source>Enabled</source>
        <translation>Ativo</translation>
    </message>
    <message>
        <source>e.g. high-rate</source>
        <translation>p. ex. taxa-alta</translation>
    </message>
    <message>
        <source>PATH OP VALUE; PATH changes; ENTRYPOINT runs</source>
        <translation>CAMINHO OP VALOR; CAMINHO changes; PONTODEENTRADA runs</translation>
    </message>
    <message>
        <source>All rules at once</source>
        <translation>Todas as regras ao mesmo tempo</translation>
    </message>
    <message>
        <source>&amp;Add</source>
        <translation>&amp;Adicionar</translation>
    </message>
    <message>
        <source>Breakpoint %1</source>
        <translation>Ponto de parada %1</translation>
    </message>
    <message>
        <source>Re&amp;move</source>
        <translation>Re&amp;mover</translation>
    </message>
    <message>
        <source>Name:</source>
        <translation>Nome:</translation>
    </message>
    <message>
        <source>Rules:</source>
        <translation>Regras:</translation>
    </message>
    <message>
        <source>Rule refused: %1</source>
        <translation>Regra recusada: %1</translation>
    </message>
    <message>
        <source>A breakpoint needs at least one rule.</source>
        <translation>Um ponto de parada precisa de pelo menos uma regra.</translation>
    </message>
    <message>
        <source>Breakpoint %1 added</source>
        <translation>Ponto de parada %1 adicionado</translation>
    </message>
    <message>
        <source>Breakpoint %1 removed</source>
        <translation>Ponto de parada %1 removido</translation>
    </message>
    <message>
        <source>Breakpoint %1 enabled</source>
        <translation>Ponto de parada %1 ativado</translation>
    </message>
    <message>
        <source>Breakpoint %1 disabled</source>
        <translation>Ponto de parada %1 desativado</translation>
    </message>
    <message>
        <source>all</source>
        <translation>todas</translation>
    </message>
    <message>
        <source>any</source>
        <translation>qualquer</translation>
    </message>
    <message>
        <source>Hit: %1</source>
        <translation>Disparou: %1</translation>
    </message>
</context>
<context>
    <name>leme::gui::breakpoints::BreakpointsFeature</name>
    <message>
        <source>&amp;Breakpoints…</source>
        <translation>&amp;Pontos de parada…</translation>
    </message>
    <message>
        <source>Breakpoint on %1</source>
        <translation>Ponto de parada em %1</translation>
    </message>
    <message>
        <source>Rule (PATH OP VALUE with OP one of &lt; &lt;= &gt; &gt;= == != crosses, or PATH changes; ';' between rules):</source>
        <translation>Regra (CAMINHO OP VALOR com OP um de &lt; &lt;= &gt; &gt;= == != crosses, ou CAMINHO changes; ';' entre regras):</translation>
    </message>
</context>
<context>
    <name>leme::gui::plots::PlotDocks</name>
    <message>
        <source>New &amp;plot</source>
        <translation>Novo &amp;gráfico</translation>
    </message>
    <message>
        <source>Open another plot, tabbed with the first</source>
        <translation>Abrir outro gráfico, em aba junto ao primeiro</translation>
    </message>
    <message>
        <source>Plots</source>
        <translation>Gráficos</translation>
    </message>
    <message>
        <source>Plot %1</source>
        <translation>Gráfico %1</translation>
    </message>
</context>
<context>
    <name>leme::gui::plots::PlotPanel</name>
    <message>
        <source>Time (s)</source>
        <translation>Tempo (s)</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pausar</translation>
    </message>
    <message>
        <source>Follow</source>
        <translation>Acompanhar</translation>
    </message>
    <message>
        <source>Fit the axes to the data as it comes; zoom (drag a rectangle, wheel) or pan (middle button, Shift+drag) to look closer</source>
        <translation>Ajustar os eixos aos dados conforme chegam; amplie (arraste um retângulo, roda) ou desloque (botão do meio, Shift+arrastar) para ver de perto</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>Limpar</translation>
    </message>
    <message>
        <source>Export PNG…</source>
        <translation>Exportar PNG…</translation>
    </message>
    <message>
        <source>Export CSV…</source>
        <translation>Exportar CSV…</translation>
    </message>
    <message>
        <source>Drag fields here from the model tree, or use its "Plot" action</source>
        <translation>Arraste campos da árvore de modelos para cá, ou use sua ação "Plotar"</translation>
    </message>
    <message>
        <source>Export plot</source>
        <translation>Exportar gráfico</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>Imagens PNG (*.png)</translation>
    </message>
    <message>
        <source>Export plot data</source>
        <translation>Exportar dados do gráfico</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>Arquivos CSV (*.csv)</translation>
    </message>
</context>
<context>
    <name>leme::gui::plots::PlotsFeature</name>
    <message>
        <source>[plots]: %1 is not a field this scenario can plot</source>
        <translation>[plots]: %1 não é um campo que este cenário possa plotar</translation>
    </message>
</context>
<context>
    <name>leme::gui::scheduler::SchedulerFeature</name>
    <message>
        <source>Scheduler</source>
        <translation>Escalonador</translation>
    </message>
</context>
<context>
    <name>leme::gui::scheduler::SchedulerPanel</name>
    <message>
        <source>Task</source>
        <translation>Tarefa</translation>
    </message>
    <message>
        <source>Entry points</source>
        <translation>Pontos de entrada</translation>
    </message>
    <message>
        <source>Period</source>
        <translation>Período</translation>
    </message>
    <message>
        <source>Next run</source>
        <translation>Próxima execução</translation>
    </message>
    <message>
        <source>Runs left</source>
        <translation>Execuções restantes</translation>
    </message>
    <message>
        <source>Last (µs)</source>
        <translation>Última (µs)</translation>
    </message>
    <message>
        <source>Mean (µs)</source>
        <translation>Média (µs)</translation>
    </message>
    <message>
        <source>Max (µs)</source>
        <translation>Máx. (µs)</translation>
    </message>
    <message>
        <source>Load (%)</source>
        <translation>Carga (%)</translation>
    </message>
    <message>
        <source>Processing time: wall-clock time of each task's run, and the share of its period it takes at real time</source>
        <translation>Tempo de processamento: tempo de relógio de cada execução da tarefa, e a fração do seu período que ela ocupa em tempo real</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>Atualizar</translation>
    </message>
    <message>
        <source>not scheduled</source>
        <translation>não agendada</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>once</source>
        <translation>uma vez</translation>
    </message>
    <message>
        <source>for ever</source>
        <translation>sempre</translation>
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
        <translation>Tarefas</translation>
    </message>
    <message>
        <source>assign %1: no thread %2</source>
        <translation>assign %1: não há thread %2</translation>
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
        <translation>Tempo de ciclo por thread (ms)</translation>
    </message>
    <message>
        <source>Processing time per task (ms)</source>
        <translation>Tempo de processamento por tarefa (ms)</translation>
    </message>
    <message>
        <source>Simulation time (s)</source>
        <translation>Tempo de simulação (s)</translation>
    </message>
    <message>
        <source>Whole instant</source>
        <translation>Instante inteiro</translation>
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
        <translation>Nova thread</translation>
    </message>
    <message>
        <source>Drop a task here to run it on a thread of its own</source>
        <translation>Solte uma tarefa aqui para executá-la em uma thread própria</translation>
    </message>
    <message>
        <source>Thread 0 (simulation)</source>
        <translation>Thread 0 (simulação)</translation>
    </message>
    <message>
        <source>Thread %1</source>
        <translation>Thread %1</translation>
    </message>
    <message>
        <source>Task</source>
        <translation>Tarefa</translation>
    </message>
    <message>
        <source>Period (s)</source>
        <translation>Período (s)</translation>
    </message>
    <message>
        <source>Last / mean (ms)</source>
        <translation>Última / média (ms)</translation>
    </message>
    <message>
        <source>Double-click to reschedule: a period, and optionally an offset (the task then runs at offset + k × period)</source>
        <translation>Clique duas vezes para reprogramar: um período e, opcionalmente, um deslocamento (a tarefa então roda em deslocamento + k × período)</translation>
    </message>
    <message>
        <source>Drag a task to another lane to run it on that thread</source>
        <translation>Arraste uma tarefa para outra faixa para executá-la nessa thread</translation>
    </message>
    <message>
        <source>Thread 0 (simulation): %1 ms an instant</source>
        <translation>Thread 0 (simulação): %1 ms por instante</translation>
    </message>
    <message>
        <source>Thread %1: %2 ms an instant</source>
        <translation>Thread %1: %2 ms por instante</translation>
    </message>
    <message>
        <source>not scheduled</source>
        <translation>não agendada</translation>
    </message>
    <message>
        <source>once</source>
        <translation>uma vez</translation>
    </message>
</context>
<context>
    <name>leme::gui::scheduler::ThreadLanes</name>
    <message>
        <source>%1 stays where it is: within a thread, tasks run in schedule order, so that the results are the same whatever the threads. Move it to another thread instead.</source>
        <translation>%1 fica onde está: dentro de uma thread, as tarefas rodam na ordem do escalonamento, para que os resultados sejam os mesmos quaisquer que sejam as threads. Mova-a para outra thread.</translation>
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
        <translation>Salvar e recarregar</translation>
    </message>
    <message>
        <source>Reload</source>
        <translation>Recarregar</translation>
    </message>
    <message>
        <source>Write the file; the simulation takes the new code between two instants</source>
        <translation>Grava o arquivo; a simulação passa ao novo código entre dois instantes</translation>
    </message>
    <message>
        <source>Load the file again as it is on disk (journaled: reload INSTANCE)</source>
        <translation>Carrega de novo o arquivo como está no disco (no diário: reload INSTÂNCIA)</translation>
    </message>
    <message>
        <source>This scenario has no Python model (docs/python.md).</source>
        <translation>Este cenário não tem modelo em Python (docs/python.md).</translation>
    </message>
    <message>
        <source>Cannot read %1</source>
        <translation>Não foi possível ler %1</translation>
    </message>
    <message>
        <source>Cannot write %1</source>
        <translation>Não foi possível gravar %1</translation>
    </message>
    <message>
        <source>%1 reloaded</source>
        <translation>%1 recarregado</translation>
    </message>
    <message>
        <source>Cannot edit %1: it is not UTF-8 text</source>
        <translation>Não é possível editar %1: não é texto UTF-8</translation>
    </message>
</context>
<context>
    <name>leme::gui::serial_obc::SerialObcFeature</name>
    <message>
        <source>Serial OBC</source>
        <translation>OBC serial</translation>
    </message>
</context>
<context>
    <name>leme::gui::serial_obc::SerialObcPanel</name>
    <message>
        <source>Serial device of the on-board computer</source>
        <translation>Dispositivo serial do computador de bordo</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>Atualizar</translation>
    </message>
    <message>
        <source>None</source>
        <translation>Nenhum</translation>
    </message>
    <message>
        <source>Odd</source>
        <translation>Ímpar</translation>
    </message>
    <message>
        <source>Even</source>
        <translation>Par</translation>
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
        <translation>Conectar</translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation>Desconectar</translation>
    </message>
    <message>
        <source>Port</source>
        <translation>Porta</translation>
    </message>
    <message>
        <source>Baud</source>
        <translation>Baud</translation>
    </message>
    <message>
        <source>Parity</source>
        <translation>Paridade</translation>
    </message>
    <message>
        <source>Flow control</source>
        <translation>Controle de fluxo</translation>
    </message>
    <message>
        <source>Last frames (hexadecimal)</source>
        <translation>Últimos quadros (hexadecimal)</translation>
    </message>
    <message>
        <source>This scenario has no ObcIF model.</source>
        <translation>Este cenário não tem modelo ObcIF.</translation>
    </message>
    <message>
        <source>refused: %1</source>
        <translation>recusado: %1</translation>
    </message>
    <message>
        <source>Connected to %1</source>
        <translation>Conectado a %1</translation>
    </message>
    <message>
        <source>Not connected</source>
        <translation>Não conectado</translation>
    </message>
    <message>
        <source>LINK FAULT: commands held</source>
        <translation>FALHA DO ENLACE: comandos mantidos</translation>
    </message>
    <message>
        <source>Frames sent %1, received %2, bad %3, garbage bytes %4, dropped %5
Round trip %6 ms, OBC cycle %7, last commands %8 s ago
Torque %9 N·m</source>
        <translation>Quadros enviados %1, recebidos %2, inválidos %3, bytes de lixo %4, descartados %5
Ida e volta %6 ms, ciclo do OBC %7, últimos comandos há %8 s
Torque %9 N·m</translation>
    </message>
    <message>
        <source>sent      %1
received  %2</source>
        <translation>enviado   %1
recebido  %2</translation>
    </message>
    <message>
        <source>refused: %1%2: %3</source>
        <translation>recusado: %1%2: %3</translation>
    </message>
</context>
<context>
    <name>leme::gui::share::ShareFeature</name>
    <message>
        <source>Share</source>
        <translation>Compartilhar</translation>
    </message>
    <message>
        <source>&amp;Share the simulation...</source>
        <translation>&amp;Compartilhar a simulação...</translation>
    </message>
    <message>
        <source>Not shared.</source>
        <translation>Não compartilhado.</translation>
    </message>
    <message>
        <source>Open a scenario first.</source>
        <translation>Abra um cenário primeiro.</translation>
    </message>
    <message>
        <source>The scenario closed; the next one is shared too.</source>
        <translation>O cenário foi fechado; o próximo também será compartilhado.</translation>
    </message>
    <message>
        <source>Not shared: %1</source>
        <translation>Não compartilhado: %1</translation>
    </message>
</context>
<context>
    <name>leme::gui::share::SharePanel</name>
    <message>
        <source>This computer only (127.0.0.1)</source>
        <translation>Somente este computador (127.0.0.1)</translation>
    </message>
    <message>
        <source>The network (all interfaces)</source>
        <translation>A rede (todas as interfaces)</translation>
    </message>
    <message>
        <source>any free port</source>
        <translation>qualquer porta livre</translation>
    </message>
    <message>
        <source>Clients watch only</source>
        <translation>Os clientes só observam</translation>
    </message>
    <message>
        <source>Start sharing</source>
        <translation>Compartilhar</translation>
    </message>
    <message>
        <source>Not shared.</source>
        <translation>Não compartilhado.</translation>
    </message>
    <message>
        <source>Client</source>
        <translation>Cliente</translation>
    </message>
    <message>
        <source>From</source>
        <translation>De</translation>
    </message>
    <message>
        <source>Steers</source>
        <translation>Comanda</translation>
    </message>
    <message>
        <source>Commands</source>
        <translation>Comandos</translation>
    </message>
    <message>
        <source>Malformed</source>
        <translation>Malformadas</translation>
    </message>
    <message>
        <source>Listen on</source>
        <translation>Escutar em</translation>
    </message>
    <message>
        <source>Port</source>
        <translation>Porta</translation>
    </message>
    <message>
        <source>Address</source>
        <translation>Endereço</translation>
    </message>
    <message>
        <source>Watch only</source>
        <translation>Somente observar</translation>
    </message>
    <message>
        <source>Token</source>
        <translation>Token</translation>
    </message>
    <message>
        <source>Stop sharing</source>
        <translation>Parar de compartilhar</translation>
    </message>
    <message>
        <source>Shared on the network: anyone with the token can %1.</source>
        <translation>Compartilhado na rede: qualquer pessoa com o token pode %1.</translation>
    </message>
    <message>
        <source>watch</source>
        <translation>observar</translation>
    </message>
    <message>
        <source>steer</source>
        <translation>comandar</translation>
    </message>
    <message>
        <source>Shared with this computer only.</source>
        <translation>Compartilhado somente com este computador.</translation>
    </message>
    <message>
        <source>no</source>
        <translation>não</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>sim</translation>
    </message>
</context>
<context>
    <name>leme::gui::thermal::ThermalFeature</name>
    <message>
        <source>Thermal</source>
        <translation>Térmico</translation>
    </message>
</context>
<context>
    <name>leme::gui::thermal::ThermalPanel</name>
    <message>
        <source>Click a node of a strip to plot its temperature</source>
        <translation>Clique num nó de uma faixa para traçar sua temperatura</translation>
    </message>
    <message>
        <source>This scenario has no thermal network.</source>
        <translation>Este cenário não tem rede térmica.</translation>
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
        <translation>ligado</translation>
    </message>
    <message>
        <source>off</source>
        <translation>desligado</translation>
    </message>
</context>
<context>
    <name>leme::gui::views3d::ViewInputsPanel</name>
    <message>
        <source>Input</source>
        <translation>Entrada</translation>
    </message>
    <message>
        <source>What</source>
        <translation>O quê</translation>
    </message>
    <message>
        <source>Field</source>
        <translation>Campo</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Estado</translation>
    </message>
    <message>
        <source>A scenario names these fields in its workbench.ini, section [views] (key = input).</source>
        <translation>Um cenário nomeia estes campos no seu workbench.ini, seção [views] (chave = entrada).</translation>
    </message>
    <message>
        <source>fed</source>
        <translation>alimentada</translation>
    </message>
</context>
<context>
    <name>leme::gui::views3d::Views3DFeature</name>
    <message>
        <source>No OpenGL: the 3D view is not available.</source>
        <translation>Sem OpenGL: a vista 3D não está disponível.</translation>
    </message>
    <message>
        <source>Attitude</source>
        <translation>Atitude</translation>
    </message>
    <message>
        <source>Orbit</source>
        <translation>Órbita</translation>
    </message>
    <message>
        <source>View inputs</source>
        <translation>Entradas das vistas</translation>
    </message>
</context>
<context>
    <name>leme::views::AttitudeView</name>
    <message>
        <source>Where the camera looks from</source>
        <translation>De onde a câmera olha</translation>
    </message>
    <message>
        <source>Free camera</source>
        <translation>Câmera livre</translation>
    </message>
    <message>
        <source>From the Sun</source>
        <translation>Do Sol</translation>
    </message>
    <message>
        <source>From CSS%1</source>
        <translation>Do CSS%1</translation>
    </message>
    <message>
        <source>Edit panels</source>
        <translation>Editar painéis</translation>
    </message>
    <message>
        <source>Drag the green handles to change the wings' offset, width and height</source>
        <translation>Arraste as alças verdes para mudar o afastamento, a largura e a altura das asas</translation>
    </message>
    <message>
        <source>Grid step the handles snap to</source>
        <translation>Passo da grade ao qual as alças se ajustam</translation>
    </message>
    <message>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <source>Body mesh…</source>
        <translation>Malha do corpo…</translation>
    </message>
    <message>
        <source>Body mesh</source>
        <translation>Malha do corpo</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Procurar…</translation>
    </message>
    <message>
        <source>Meshes (*.gltf *.glb *.obj *.stl);;All files (*)</source>
        <translation>Malhas (*.gltf *.glb *.obj *.stl);;Todos os arquivos (*)</translation>
    </message>
    <message>
        <source>File (empty: the cubes)</source>
        <translation>Arquivo (vazio: os cubos)</translation>
    </message>
    <message>
        <source>Scale</source>
        <translation>Escala</translation>
    </message>
    <message>
        <source>Offset (x, y, z)</source>
        <translation>Deslocamento (x, y, z)</translation>
    </message>
    <message>
        <source>Body mesh shown</source>
        <translation>Malha do corpo exibida</translation>
    </message>
    <message>
        <source>Edit mode: drag a green handle; it snaps to %1 m</source>
        <translation>Modo de edição: arraste uma alça verde; ela se ajusta a %1 m</translation>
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
        <translation>erro: %1</translation>
    </message>
    <message>
        <source>error: no scenario is open</source>
        <translation>erro: nenhum cenário está aberto</translation>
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
        <translation>recusado: %1</translation>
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
        <translation>Comandos, como num diário de intervenções sem a coluna de tempo:
  set CAMINHO VALOR      muda um valor (CAMINHO[i] para um elemento)
  force CAMINHO VALOR    mantém um valor até o unforce
  unforce CAMINHO        devolve o campo ao seu modelo
  trigger CAMINHO        executa um ponto de entrada uma vez
  link DE -&gt; PARA        liga uma saída a uma entrada (X[i] para um elemento)
  unlink PARA            remove as ligações de uma entrada
  reschedule TAREFA PERÍODO [DESLOCAMENTO]   executa uma tarefa a cada PERÍODO segundos
  clear                  limpa este console
Valores: true/false, números, [a,b,c], nomes de enumeração.</translation>
    </message>
</context>
<context>
    <name>leme::views::EventLogModel</name>
    <message>
        <source>info</source>
        <translation>informação</translation>
    </message>
    <message>
        <source>warning</source>
        <translation>aviso</translation>
    </message>
    <message>
        <source>error</source>
        <translation>erro</translation>
    </message>
    <message>
        <source>event</source>
        <translation>evento</translation>
    </message>
    <message>
        <source>debug</source>
        <translation>depuração</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>Tempo (s)</translation>
    </message>
    <message>
        <source>Level</source>
        <translation>Nível</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>Origem</translation>
    </message>
    <message>
        <source>Message</source>
        <translation>Mensagem</translation>
    </message>
</context>
<context>
    <name>leme::views::EventLogPanel</name>
    <message>
        <source>Filter by text</source>
        <translation>Filtrar por texto</translation>
    </message>
    <message>
        <source>Follow</source>
        <translation>Acompanhar</translation>
    </message>
    <message>
        <source>Keep the newest message in view</source>
        <translation>Manter visível a mensagem mais recente</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>Limpar</translation>
    </message>
    <message>
        <source>Export…</source>
        <translation>Exportar…</translation>
    </message>
    <message>
        <source>Export log</source>
        <translation>Exportar registro</translation>
    </message>
    <message>
        <source>Text files (*.txt *.log)</source>
        <translation>Arquivos de texto (*.txt *.log)</translation>
    </message>
    <message>
        <source>Cannot write %1: %2</source>
        <translation>Não foi possível gravar %1: %2</translation>
    </message>
</context>
<context>
    <name>leme::views::FrameSurface</name>
    <message>
        <source>No OpenGL: the 3D view is not available.</source>
        <translation>Sem OpenGL: a vista 3D não está disponível.</translation>
    </message>
</context>
<context>
    <name>leme::views::ModelTreeModel</name>
    <message>
        <source>input</source>
        <translation>entrada</translation>
    </message>
    <message>
        <source>output</source>
        <translation>saída</translation>
    </message>
    <message>
        <source>parameter</source>
        <translation>parâmetro</translation>
    </message>
    <message>
        <source>entry point</source>
        <translation>ponto de entrada</translation>
    </message>
    <message>
        <source>forced</source>
        <translation>forçado</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Nome</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Valor</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Unidade</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>Tipo</translation>
    </message>
    <message>
        <source>Forced</source>
        <translation>Forçado</translation>
    </message>
    <message>
        <source>%1: not a value: %2</source>
        <translation>%1: não é um valor: %2</translation>
    </message>
    <message>
        <source>Depends on: %1</source>
        <translation>Depende de: %1</translation>
    </message>
    <message>
        <source>Affects (%1 in all): %2</source>
        <translation>Afeta (%1 ao todo): %2</translation>
    </message>
</context>
<context>
    <name>leme::views::ModelTreePanel</name>
    <message>
        <source>Filter by name</source>
        <translation>Filtrar por nome</translation>
    </message>
    <message>
        <source>Set value…</source>
        <translation>Definir valor…</translation>
    </message>
    <message>
        <source>Force…</source>
        <translation>Forçar…</translation>
    </message>
    <message>
        <source>Unforce</source>
        <translation>Liberar</translation>
    </message>
    <message>
        <source>Plot</source>
        <translation>Plotar</translation>
    </message>
    <message>
        <source>Trigger</source>
        <translation>Disparar</translation>
    </message>
    <message>
        <source>Copy path</source>
        <translation>Copiar caminho</translation>
    </message>
    <message>
        <source>Force %1</source>
        <translation>Forçar %1</translation>
    </message>
    <message>
        <source>Set %1</source>
        <translation>Definir %1</translation>
    </message>
    <message>
        <source>Value:</source>
        <translation>Valor:</translation>
    </message>
    <message>
        <source>Dependencies…</source>
        <translation>Dependências…</translation>
    </message>
    <message>
        <source>(nothing)</source>
        <translation>(nada)</translation>
    </message>
    <message>
        <source>Depends on:
  %1

Affects, directly or through links:
  %2</source>
        <translation>Depende de:
  %1

Afeta, diretamente ou por ligações:
  %2</translation>
    </message>
    <message>
        <source>Dependencies of %1</source>
        <translation>Dependências de %1</translation>
    </message>
    <message>
        <source>Link from…</source>
        <translation>Ligar de…</translation>
    </message>
    <message>
        <source>Link into %1</source>
        <translation>Ligar em %1</translation>
    </message>
    <message>
        <source>Output (Instance.Field, or Instance.Field[i] for one element):</source>
        <translation>Saída (Instância.Campo, ou Instância.Campo[i] para um elemento):</translation>
    </message>
    <message>
        <source>Unlink</source>
        <translation>Desligar</translation>
    </message>
    <message>
        <source>Bind a widget…</source>
        <translation>Ligar um widget…</translation>
    </message>
    <message>
        <source>Add a breakpoint…</source>
        <translation>Adicionar um ponto de parada…</translation>
    </message>
</context>
<context>
    <name>leme::views::OrbitView</name>
    <message>
        <source>Albedo layer drawn on the Earth</source>
        <translation>Camada de albedo desenhada sobre a Terra</translation>
    </message>
    <message>
        <source>No albedo layer</source>
        <translation>Sem camada de albedo</translation>
    </message>
    <message>
        <source>Reflectivity</source>
        <translation>Refletividade</translation>
    </message>
    <message>
        <source>Simulated albedo</source>
        <translation>Albedo simulado</translation>
    </message>
    <message>
        <source>Cells the spacecraft sees</source>
        <translation>Células que o satélite vê</translation>
    </message>
    <message>
        <source>Cells CSS%1 sees</source>
        <translation>Células que o CSS%1 vê</translation>
    </message>
    <message>
        <source>Opacity of the albedo layer</source>
        <translation>Opacidade da camada de albedo</translation>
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
        <translation>afastamento</translation>
    </message>
    <message>
        <source>width</source>
        <translation>largura</translation>
    </message>
    <message>
        <source>height</source>
        <translation>altura</translation>
    </message>
</context>
<context>
    <name>leme::views::Scene3DWidget</name>
    <message>
        <source>Reset view</source>
        <translation>Restaurar vista</translation>
    </message>
    <message>
        <source>Screenshot…</source>
        <translation>Captura de tela…</translation>
    </message>
    <message>
        <source>Save the view</source>
        <translation>Salvar a vista</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>Imagens PNG (*.png)</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 salvo</translation>
    </message>
    <message>
        <source>Cannot save %1</source>
        <translation>Não foi possível salvar %1</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Steer a running spacecraft simulation.</source>
        <translation>Conduza uma simulação de satélite em execução.</translation>
    </message>
    <message>
        <source>Simulated seconds to run (AFAP) before the screenshot.</source>
        <translation>Segundos simulados a executar (AFAP) antes da captura.</translation>
    </message>
    <message>
        <source>Scenario folder, .leme file or session folder (default: the baseline).</source>
        <translation>Pasta de cenário, arquivo .leme ou pasta de sessão (padrão: o cenário base).</translation>
    </message>
    <message>
        <source>Open the attitude and orbit docks (closed by default: without a GPU they are drawn in software).</source>
        <translation>Abre os painéis de atitude e de órbita (fechados por padrão: sem GPU são desenhados em software).</translation>
    </message>
    <message>
        <source>Grab the whole window to FILE and quit (with the scenario's own layout, as a new user sees it).</source>
        <translation>Captura a janela inteira em ARQUIVO e sai (com o arranjo do próprio cenário, como um novo usuário o vê).</translation>
    </message>
    <message>
        <source>Replay the steering journal FILE on the scenario once it is open (checked whole first, as leme-cli run --journal does).</source>
        <translation>Reproduz o diário de comandos ARQUIVO no cenário assim que aberto (verificado por inteiro antes, como faz leme-cli run --journal).</translation>
    </message>
</context>
</TS>
