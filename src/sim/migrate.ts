/**
 * Versions of the scene format. Every link ever shared must keep opening: a scene of an older
 * version is brought up to the current one step by step, each step one function.
 *
 * To add version 2: in scene.ts set SCENE_VERSION = 2 and change the types; give version 1 an
 * `upgrade` (a function from a full version 1 value to a full version 2 value) and add the entry
 * `2: { template: VERSION_2_TEMPLATE }` (the compact form of version 2 links, compact.ts). Links
 * of version 1 are then expanded with the version 1 template and upgraded once.
 *
 * A scene of a newer version than this Motion Lab knows is refused with 'newer-version' and a
 * message saying so, never guessed at.
 */
import { expand, VERSION_1_TEMPLATE, type CompactTemplate } from './sharing/compact';
import { SCENE_VERSION } from './scene';
import { sceneError, type SceneError, type SceneResult } from './scene-error';
import { precheckCounts, validateScene } from './schema';

export type SceneObject = Readonly<Record<string, unknown>>;

export interface VersionFormat {
  /** The compact form of links written by this version (fields that may be left out). */
  readonly template: CompactTemplate;
  /** From a full value of this version to a full value of the next; absent for the newest. */
  readonly upgrade?: (scene: SceneObject) => SceneObject;
}

/** Every version this Motion Lab reads, keyed by version number. */
export const VERSION_FORMATS: Readonly<Record<number, VersionFormat>> = {
  1: { template: VERSION_1_TEMPLATE },
};

export type MigrationResult =
  | { readonly ok: true; readonly value: SceneObject; readonly fromVersion: number }
  | { readonly ok: false; readonly error: SceneError };

const isPlainObject = (value: unknown): value is SceneObject =>
  typeof value === 'object' && value !== null && !Array.isArray(value);

const describe = (value: unknown): string => {
  if (value === undefined) return 'none';
  if (typeof value === 'string') return `the text ${JSON.stringify(value.slice(0, 20))}`;
  if (typeof value === 'number') return String(value);
  if (value === null) return 'null';
  return Array.isArray(value) ? 'a list' : `a ${typeof value}`;
};

/**
 * Bring a parsed scene value (JSON) of any known version up to `current`: expand its compact
 * form with its version's template, then apply each version's upgrade in turn. The result is not
 * yet validated (see `readScene`). `formats` and `current` are parameters so tests can exercise
 * a multi-version chain.
 */
export function migrateScene(
  raw: unknown,
  formats: Readonly<Record<number, VersionFormat>> = VERSION_FORMATS,
  current: number = SCENE_VERSION,
): MigrationResult {
  if (!isPlainObject(raw)) {
    return sceneError(
      'invalid',
      `The scene must be an object, but the link holds ${describe(raw)}.`,
    );
  }
  const version = raw['version'];
  if (typeof version !== 'number' || !Number.isInteger(version) || version < 1) {
    return sceneError(
      'unknown-version',
      `The scene has no valid version number (found ${describe(version)}); Motion Lab scenes ` +
        `have version 1 to ${current}.`,
      typeof version === 'number' ? { version } : {},
    );
  }
  if (version > current) {
    return sceneError(
      'newer-version',
      `This scene was made by a newer Motion Lab (version ${version}); this one reads versions ` +
        `up to ${current}. Open the link with the newest Motion Lab.`,
      { version },
    );
  }
  const format = formats[version];
  if (format === undefined) {
    return sceneError('unknown-version', `Motion Lab has no scene format version ${version}.`, {
      version,
    });
  }
  let value = expand(raw, format.template) as SceneObject;
  for (let step = version; step < current; step++) {
    const upgrade = formats[step]?.upgrade;
    if (upgrade === undefined) {
      return sceneError('unknown-version', `Motion Lab cannot upgrade version ${step} scenes.`, {
        version,
      });
    }
    value = { ...upgrade(value), version: step + 1 };
  }
  return { ok: true, value, fromVersion: version };
}

/**
 * A scene from outside, whatever its version, as a valid current Scene: migrate, then validate
 * against the schema. The one road in for links, storage and lesson files.
 */
export function readScene(raw: unknown): SceneResult {
  // Counts first: a list over its cap is refused by its length, before expand copies it.
  const counted = precheckCounts(raw);
  if (counted !== null) {
    return sceneError('invalid', `The scene is not valid: ${counted.message}.`, {
      path: counted.path,
    });
  }
  const migrated = migrateScene(raw);
  if (!migrated.ok) return migrated;
  const validated = validateScene(migrated.value);
  if (validated.ok) return { ok: true, scene: validated.scene };
  const first = validated.issues[0];
  return sceneError('invalid', `The scene is not valid: ${first.message}.`, { path: first.path });
}
