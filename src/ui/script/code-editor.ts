/**
 * The script's code editor: CodeMirror 6 with the motion script's own Lezer parser (sim/script)
 * as an LRLanguage, so highlighting and the syntax tree come from the grammar the compiler uses;
 * error markers are CodeMirror lint diagnostics at the compiler's ranges, with its line:column
 * messages; undo is CodeMirror's history. Loaded with a dynamic import when the Script panel
 * opens (panel.ts), so the first frame does not wait for it. CodeMirror needs no eval (the page's
 * `script-src 'self'` holds); it is mounted in a shadow root so that its styles are adopted
 * constructed sheets, not <style> elements (the page's `style-src 'self'`).
 */
import { defaultKeymap, history, historyKeymap } from '@codemirror/commands';
import {
  defaultHighlightStyle,
  LanguageSupport,
  LRLanguage,
  syntaxHighlighting,
} from '@codemirror/language';
import { lintGutter, setDiagnostics, type Diagnostic } from '@codemirror/lint';
import { EditorState } from '@codemirror/state';
import { EditorView, keymap, lineNumbers } from '@codemirror/view';
import { parser, type ScriptDiagnostic } from '../../sim/script';

export const motionScriptLanguage = LRLanguage.define({
  name: 'motion-script',
  parser,
  languageData: { commentTokens: { line: '#' } },
});

/**
 * Typed spaces reach a contenteditable as U+00A0 in Chromium (a space before a word typed later);
 * the grammar's whitespace is ASCII, so the editor's text is read with plain spaces (the same
 * length: offsets, diagnostics and the selection agree with the document).
 */
const NO_BREAK_SPACE = /\u00a0/g;
const plainText = (text: string): string => text.replace(NO_BREAK_SPACE, ' ');

export interface CodeEditor {
  readonly view: EditorView;
  text(): string;
  /** Replace the whole text (an outside change: undo, a dragged bar), keeping the history. */
  setText(text: string): void;
  /** Show the compiler's diagnostics as markers (error, unsupported as warning). */
  showDiagnostics(diagnostics: readonly ScriptDiagnostic[]): void;
  /** Put the cursor at an offset and scroll there. */
  select(offset: number): void;
  destroy(): void;
}

export function createCodeEditor(
  parent: HTMLElement,
  initial: string,
  onChange: (text: string) => void,
  onCursor: (offset: number) => void,
): CodeEditor {
  // In a shadow root CodeMirror's styles (style-mod) go in as a constructed sheet adopted by the
  // root; on the document they would be a <style> element, which `style-src 'self'` refuses.
  const shadow = parent.shadowRoot ?? parent.attachShadow({ mode: 'open' });
  const mount = document.createElement('div');
  shadow.replaceChildren(mount);
  const view = new EditorView({
    root: shadow,
    parent: mount,
    state: EditorState.create({
      doc: initial,
      extensions: [
        lineNumbers(),
        history(),
        keymap.of([...defaultKeymap, ...historyKeymap]),
        new LanguageSupport(motionScriptLanguage),
        syntaxHighlighting(defaultHighlightStyle),
        lintGutter(),
        EditorView.contentAttributes.of({ 'aria-label': 'Motion script' }),
        EditorView.updateListener.of((update) => {
          if (update.docChanged) onChange(plainText(update.state.doc.toString()));
          if (update.selectionSet || update.docChanged) onCursor(update.state.selection.main.head);
        }),
      ],
    }),
  });
  return {
    view,
    text: () => plainText(view.state.doc.toString()),
    setText(text) {
      if (text === plainText(view.state.doc.toString())) return;
      view.dispatch({ changes: { from: 0, to: view.state.doc.length, insert: text } });
    },
    showDiagnostics(diagnostics) {
      const length = view.state.doc.length;
      const markers: Diagnostic[] = diagnostics.map((d) => ({
        from: Math.min(d.from, length),
        to: Math.min(Math.max(d.to, d.from), length),
        severity: d.severity === 'error' ? 'error' : 'warning',
        message: d.message,
      }));
      view.dispatch(setDiagnostics(view.state, markers));
    },
    select(offset) {
      const head = Math.min(offset, view.state.doc.length);
      view.dispatch({ selection: { anchor: head }, scrollIntoView: true });
    },
    destroy: () => view.destroy(),
  };
}
