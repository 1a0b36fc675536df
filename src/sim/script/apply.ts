/**
 * The script in the scene (issue 12): `applyScript` compiles a source against the scene and, when
 * it compiles, returns the compiled scene carrying that source (`scene.script`), so the scene
 * keeps the last script that compiled; on errors it returns them and no scene. `scriptOwners`
 * says which statements set what a hand edit changed (never a silent conflict): it compiles the
 * scene's own script against the scene and names, for every object whose curve, speed,
 * orientation or trail differs from what the script makes, the statements that set that part.
 */
import type { MovingObject, Scene } from '../scene';
import { compileScript, type CompiledStatement, type CompileResult } from './compile';
import type { ScriptDiagnostic } from './source-position';

export type ApplyResult =
  | {
      readonly ok: true;
      readonly scene: Scene;
      readonly result: Extract<CompileResult, { ok: true }>;
    }
  | { readonly ok: false; readonly diagnostics: readonly ScriptDiagnostic[] };

export function applyScript(scene: Scene, source: string): ApplyResult {
  if (source.trim() === '')
    return {
      ok: true,
      scene: { ...scene, script: null },
      result: compileScript('', scene) as Extract<CompileResult, { ok: true }>,
    };
  const result = compileScript(source, scene);
  if (!result.ok)
    return { ok: false, diagnostics: result.diagnostics.filter((d) => d.severity === 'error') };
  return { ok: true, scene: { ...result.scene, script: { source } }, result };
}

export type OwnedPart = 'curve' | 'speed' | 'orientation' | 'trail';

const PART_OF_KIND: Readonly<Record<string, OwnedPart>> = {
  follow: 'speed',
  phases: 'speed',
  turn: 'orientation',
  face: 'orientation',
  'look-along-path': 'orientation',
  trail: 'trail',
};

export interface Ownership {
  readonly objectId: string;
  readonly part: OwnedPart;
  readonly statements: readonly CompiledStatement[];
  readonly message: string;
}

const same = (a: unknown, b: unknown): boolean => JSON.stringify(a) === JSON.stringify(b);

function differingParts(made: MovingObject, actual: MovingObject): OwnedPart[] {
  const parts: OwnedPart[] = [];
  if (made.curveId !== actual.curveId) parts.push('curve');
  if (!same(made.speed, actual.speed)) parts.push('speed');
  if (!same(made.orientation, actual.orientation)) parts.push('orientation');
  if (made.trail !== actual.trail) parts.push('trail');
  return parts;
}

/** The script's claims the scene no longer matches (empty when script and scene agree). */
export function scriptOwners(scene: Scene): Ownership[] {
  const source = scene.script?.source;
  if (!source) return [];
  const result = compileScript(source, scene);
  if (!result.ok) return [];
  const owners: Ownership[] = [];
  for (const made of result.scene.objects) {
    const actual = scene.objects.find((o) => o.id === made.id);
    if (actual === undefined) continue;
    for (const part of differingParts(made, actual)) {
      const statements = result.statements.filter(
        (s) =>
          s.objectId === made.id &&
          (PART_OF_KIND[s.kind] === part || (part === 'curve' && s.kind === 'follow')),
      );
      if (statements.length === 0) continue;
      const lines = statements.map((s) => `line ${s.line}`).join(', ');
      owners.push({
        objectId: made.id,
        part,
        statements,
        message:
          `${actual.name}’s ${part} is set by the script (${lines}); your edit differs from it. ` +
          'Change the script there, or the next compile of the script puts the script’s back.',
      });
    }
  }
  return owners;
}
