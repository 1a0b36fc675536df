// The Script panel's code editor in Chromium: the motion script's grammar parses in the page as in
// Node, and a compile error is marked at its range with the compiler's line:column message.
import { describe, expect, it } from 'vitest';
import { forceLinting } from '@codemirror/lint';
import { analyzeScript, compileScript } from '../../../../src/sim/script';
import { createScene } from '../../../../src/sim/default-scene';
import { createCodeEditor } from '../../../../src/ui/script/code-editor';

const GOOD = 'actor Ball is object "Object 1"\nBall: follow curve 1 from 0 to 60 ease sine\n';

describe('the script editor', () => {
  it('parses a valid script in the browser without diagnostics', () => {
    const analysis = analyzeScript(GOOD);
    expect(analysis.diagnostics.map((d) => d.message)).toEqual([]);
  });

  it('marks an error at the compiler’s range with its line:column message', async () => {
    const source = 'actor Ball is object "Object 1"\nBall: follow curve 1 frm 0 to 60\n';
    const host = document.createElement('div');
    document.body.append(host);
    const editor = createCodeEditor(
      host,
      source,
      () => undefined,
      () => undefined,
    );
    const result = compileScript(source, createScene());
    expect(result.ok).toBe(false);
    const errors = result.diagnostics.filter((d) => d.severity === 'error');
    expect(errors[0]!.message).toMatch(/^2:\d+: /);
    editor.showDiagnostics(errors);
    forceLinting(editor.view);
    await new Promise((resolve) => requestAnimationFrame(resolve));
    const marked = host.shadowRoot!.querySelector('.cm-lintRange-error');
    expect(marked).not.toBeNull();
    const from = editor.view.posAtDOM(marked!, 0);
    expect(from).toBe(errors[0]!.from);
    editor.destroy();
    host.remove();
  });
});
