<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="pt_BR">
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
    <name>leme::views::ConsolePanel</name>
    <message>
        <source>set|force|unforce|trigger PATH [VALUE]   (help)</source>
        <translation>set|force|unforce|trigger CAMINHO [VALOR]   (help)</translation>
    </message>
    <message>
        <source>Commands, as in a steering journal without the time column:
  set PATH VALUE      change a value (PATH[i] for one element)
  force PATH VALUE    hold a value until unforced
  unforce PATH        give the field back to its model
  trigger PATH        run an entry point once
  clear               empty this console
Values: true/false, numbers, [a,b,c], enum names.</source>
        <translation>Comandos, como num diário de intervenções sem a coluna de tempo:
  set CAMINHO VALOR      muda um valor (CAMINHO[i] para um elemento)
  force CAMINHO VALOR    mantém um valor até o unforce
  unforce CAMINHO        devolve o campo ao seu modelo
  trigger CAMINHO        executa um ponto de entrada uma vez
  clear                  limpa este console
Valores: true/false, números, [a,b,c], nomes de enumeração.</translation>
    </message>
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
</context>
<context>
    <name>main</name>
    <message>
        <source>Steer a running spacecraft simulation.</source>
        <translation>Conduza uma simulação de satélite em execução.</translation>
    </message>
    <message>
        <source>Scenario folder or .leme file (default: the baseline).</source>
        <translation>Pasta de cenário ou arquivo .leme (padrão: o cenário de referência).</translation>
    </message>
    <message>
        <source>Grab the whole window to FILE and quit.</source>
        <translation>Captura a janela inteira em ARQUIVO e sai.</translation>
    </message>
    <message>
        <source>Simulated seconds to run (AFAP) before the screenshot.</source>
        <translation>Segundos simulados a executar (AFAP) antes da captura.</translation>
    </message>
</context>
</TS>
