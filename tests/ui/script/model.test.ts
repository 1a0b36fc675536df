import { describe, expect, it } from 'vitest';
import { defaultScene, sampleScenes } from '../../../src/sim/default-scene';
import { analyzeScript } from '../../../src/sim/script';
import { applyScript, scriptOwners } from '../../../src/sim/script/apply';
import { withSpeed } from '../../../src/sim/speed/edits';
import { draggedSpan, statementBars } from '../../../src/ui/script/bars-model';
import { scriptMessages, statementAt } from '../../../src/ui/script/model';

const SOURCE =
  'actor Ball is object "Object 1"\nBall: follow curve 1 from 10 to 70 ease sine\nBall: trail on\n';

describe('the script in the scene', () => {
  it('a script that compiles becomes the scene’s, with the compiled motion', () => {
    const applied = applyScript(defaultScene(), SOURCE);
    if (!applied.ok) throw new Error('must compile');
    expect(applied.scene.script).toEqual({ source: SOURCE });
    expect(applied.scene.objects[0]!.speed.kind).toBe('keys');
    expect(applied.scene.objects[0]!.trail).toBe(true);
  });

  it('a script with an error gives its line:column messages and no scene', () => {
    const applied = applyScript(
      defaultScene(),
      'actor Ball is object "Object 1"\nBall: follow curve 1 frm 0\n',
    );
    expect(applied.ok).toBe(false);
    if (!applied.ok) expect(applied.diagnostics[0]!.message).toMatch(/^2:\d+: /);
    const shown = scriptMessages('x', applied);
    expect(shown.error).toBe(true);
    expect(shown.text).toMatch(/keeps the last script that compiled/);
  });

  it('a hand edit of a part the script sets names the statement’s line', () => {
    const applied = applyScript(defaultScene(), SOURCE);
    if (!applied.ok) throw new Error('must compile');
    expect(scriptOwners(applied.scene)).toEqual([]);
    const edited = withSpeed(applied.scene, applied.scene.objects[0]!.id, { kind: 'constant' });
    const owners = scriptOwners(edited);
    expect(owners.map((o) => o.part)).toEqual(['speed']);
    expect(owners[0]!.message).toMatch(/line 2/);
  });

  it('the lecture-ease sample’s script owns nothing it disagrees with', () => {
    const sample = sampleScenes.find((s) => s.id === 'lecture-ease-script')!;
    expect(scriptOwners(sample.scene)).toEqual([]);
  });
});

describe('statement bars', () => {
  it('one bar per running statement, placed by its frames on the timeline', () => {
    const bars = statementBars(SOURCE, 120);
    expect(bars.map((b) => [b.index, b.start, b.end, b.line])).toEqual([
      [0, 10, 70, 2],
      [1, 70, 70, 3],
    ]);
    expect(bars[0]!.left).toBeCloseTo(10 / 120, 12);
    expect(bars[0]!.width).toBeCloseTo(60 / 120, 12);
  });

  it('a move keeps the length and stays on the timeline; a stretch never goes below its start', () => {
    expect(draggedSpan({ start: 10, end: 70 }, 29.6, 'move', 120)).toEqual({ start: 40, end: 100 });
    expect(draggedSpan({ start: 10, end: 70 }, 100, 'move', 120)).toEqual({ start: 60, end: 120 });
    expect(draggedSpan({ start: 10, end: 70 }, -30, 'move', 120)).toEqual({ start: 0, end: 60 });
    expect(draggedSpan({ start: 10, end: 70 }, -100, 'stretch', 120)).toEqual({
      start: 10,
      end: 10,
    });
  });

  it('the cursor’s statement and its actor’s object', () => {
    const scene = defaultScene();
    const analysis = analyzeScript(SOURCE);
    const offset = SOURCE.indexOf('trail');
    expect(statementAt(analysis, offset, scene)).toEqual({
      index: 1,
      objectId: scene.objects[0]!.id,
    });
    expect(statementAt(analysis, 3, scene)).toEqual({ index: null, objectId: null });
  });
});
