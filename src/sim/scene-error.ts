/**
 * Why a scene from outside (a link, localStorage) could not be opened. Every code has one cause,
 * so the app and the tests can tell them apart; every message is a sentence for a teacher or a
 * student, saying what was wrong and, where there is one, what to do.
 */
import type { Scene } from './scene';

export type SceneErrorCode =
  /** No scene text at all (an empty `#s=`). */
  | 'empty'
  /** Longer than a link can be, or larger than MAX_SCENE_BYTES once decompressed (a bomb). */
  | 'too-large'
  /** A character outside base64url: the text was edited or mangled. */
  | 'not-base64'
  /** Fewer bytes than the link says it has: the link was cut off. */
  | 'truncated'
  /** The first byte names a link format this Motion Lab does not know. */
  | 'unknown-format'
  /** The compressed data cannot be decompressed. */
  | 'not-compressed'
  /** The data decompresses but its checksum does not match, or extra bytes follow it. */
  | 'corrupted'
  /** The decompressed text is not UTF-8 JSON. */
  | 'not-json'
  /** The scene has no usable version number. */
  | 'unknown-version'
  /** The scene comes from a newer Motion Lab than this one. */
  | 'newer-version'
  /** The scene breaks the schema: a field is missing, of the wrong type or out of range. */
  | 'invalid';

export interface SceneError {
  readonly code: SceneErrorCode;
  readonly message: string;
  /** For 'invalid': the field, e.g. "curves[0].points[3][1]". */
  readonly path?: string;
  /** For 'newer-version' and 'unknown-version': the version found, if it is a number. */
  readonly version?: number;
}

export type SceneResult =
  { readonly ok: true; readonly scene: Scene } | { readonly ok: false; readonly error: SceneError };

export const sceneError = (
  code: SceneErrorCode,
  message: string,
  extra: { path?: string; version?: number } = {},
): { readonly ok: false; readonly error: SceneError } => ({
  ok: false,
  error: { code, message, ...extra },
});
