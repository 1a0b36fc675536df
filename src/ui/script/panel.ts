/**
 * The Script panel: the motion script in a code editor (CodeMirror, loaded when the panel opens),
 * compiled into the scene as you type (sim/script `applyScript`; a script with errors leaves the
 * scene at the last one that compiled, and its errors are marked with line:column messages);
 * the cursor's statement is selected (its bar on the timeline and its actor's object light up).
 * An outside change of the scene's script (undo, a dragged bar) replaces the text.
 */
import { analyzeScript } from '../../sim/script';
import { applyScript } from '../../sim/script/apply';
import type { AppContext, Panel } from '../context';
import { element } from '../dom';
import type { CodeEditor } from './code-editor';
import { scriptMessages, statementAt } from './model';
import { statementSelection } from './selection';

/** Typing pause before a compile (ms): a 200-line script compiles in tens of ms. */
const COMPILE_DELAY = 250;

export function mountScriptPanel(container: HTMLElement, context: AppContext): Panel {
  const { store } = context;
  const host = element('div', { className: 'script__editor', data: { field: 'script' } });
  const messages = element('p', {
    className: 'script__messages',
    attributes: { 'aria-live': 'polite', 'data-field': 'script-messages' },
    text: 'Loading the editor…',
  });
  container.append(
    element('p', {
      className: 'ml-hint',
      text: 'Write the motion as a storyboard (docs/script.md). Each statement is a bar on the timeline: drag it to change its frames.',
    }),
    host,
    messages,
  );
  let editor: CodeEditor | null = null;
  let disposed = false;
  let timer: ReturnType<typeof setTimeout> | undefined;
  let lastCommitted = store.scene.script?.source ?? '';

  const compile = (text: string): void => {
    const applied = applyScript(store.scene, text);
    const shown = scriptMessages(text, applied);
    messages.textContent = shown.text;
    messages.classList.toggle('script__messages--error', shown.error);
    editor?.showDiagnostics(shown.diagnostics);
    if (!applied.ok || text === (store.scene.script?.source ?? '')) return;
    lastCommitted = text;
    const result = store.commit(applied.scene, { coalesce: 'script-typing' });
    if (!result.ok) messages.textContent = result.message;
  };
  const onCursor = (offset: number): void => {
    const text = editor?.text() ?? '';
    const found = statementAt(analyzeScript(text), offset, store.scene);
    statementSelection.set(found);
  };

  void import('./code-editor')
    .then(({ createCodeEditor }) => {
      if (disposed) return;
      editor = createCodeEditor(
        host,
        lastCommitted,
        (text) => {
          clearTimeout(timer);
          timer = setTimeout(() => compile(text), COMPILE_DELAY);
        },
        onCursor,
      );
      compile(lastCommitted);
    })
    .catch((error: unknown) => {
      messages.textContent = `The editor could not be loaded: ${String(error)}`;
    });

  const unsubscribe = store.subscribe((scene) => {
    const source = scene.script?.source ?? '';
    if (editor !== null && source !== lastCommitted) {
      lastCommitted = source;
      clearTimeout(timer);
      editor.setText(source);
      clearTimeout(timer);
      compile(source);
    }
  });
  const unselect = statementSelection.subscribe((selection) => {
    if (editor === null || selection.index === null) return;
    const statement = analyzeScript(editor.text()).statements[selection.index];
    const head = editor.view.state.selection.main.head;
    if (statement && (head < statement.from || head > statement.to)) editor.select(statement.from);
  });
  return {
    dispose() {
      disposed = true;
      clearTimeout(timer);
      unsubscribe();
      unselect();
      editor?.destroy();
      container.replaceChildren();
    },
  };
}
