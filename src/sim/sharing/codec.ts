/**
 * A scene as link text and back. Encoding: the compact form of the scene (compact.ts) as exact
 * JSON text (json-text.ts), UTF-8, compressed with the platform's
 * CompressionStream('deflate-raw'), framed, and written in base64url.
 *
 * The frame is five to eight bytes around the compressed data:
 *
 *   [format = 1] [compressed length, unsigned LEB128] [deflate-raw data] [CRC-32 of the text, big-endian]
 *
 * The length tells a link that was cut off ('truncated') from one that was changed; the CRC
 * catches a changed character that still decompresses to some text ('corrupted'), which raw
 * deflate alone cannot, and the format byte leaves room for another encoding later.
 *
 * Decoding never throws and never trusts the input: the text length is capped, decompression is
 * streamed and aborted past MAX_SCENE_BYTES (a few hundred bytes of zeros can inflate to
 * gigabytes), and the JSON is migrated and validated (migrate.ts, schema.ts) before a Scene is
 * returned. Nothing from a link is ever evaluated as code: it is parsed as JSON data only.
 */
import { decodeBase64Url, encodeBase64Url } from './base64url';
import { compact } from './compact';
import { crc32 } from './crc32';
import { checkJsonShape, toJsonText, type JsonShapeProblem } from './json-text';
import { SCENE_LIMITS } from '../limits';
import { readScene, VERSION_FORMATS } from '../migrate';
import { SCENE_VERSION, type Scene } from '../scene';
import { sceneError, type SceneError, type SceneResult } from '../scene-error';
import { validateScene } from '../schema';

export type { SceneError, SceneErrorCode } from '../scene-error';
export type DecodeResult = SceneResult;

/** The only link format so far. */
export const LINK_FORMAT = 1;
/** Largest scene text accepted after decompression: 1 MiB, far above any drawn scene. */
export const MAX_SCENE_BYTES = 1024 * 1024;
/**
 * Longest link text accepted: 2 MB characters is Chromium's URL limit, and a valid link of a
 * 1 MiB scene is far shorter (deflate makes JSON several times smaller).
 */
export const MAX_LINK_CHARACTERS = 2 * 1024 * 1024;

const CRC_BYTES = 4;

async function deflateRaw(bytes: Uint8Array): Promise<Uint8Array> {
  const stream = new Blob([bytes as BlobPart])
    .stream()
    .pipeThrough(new CompressionStream('deflate-raw'));
  return new Uint8Array(await new Response(stream).arrayBuffer());
}

type InflateResult =
  | { readonly ok: true; readonly bytes: Uint8Array }
  | { readonly ok: false; readonly reason: 'too-large' | 'not-compressed' };

/**
 * Input is fed to the decompressor this many bytes at a time, on demand. A decompressor turns a
 * written chunk into output all at once (Chromium's does, whatever the reader wants), and deflate
 * expands by at most 1032:1, so one step makes at most ~264 KB: the cap below is checked before
 * a bomb can grow further.
 */
const INFLATE_INPUT_CHUNK = 256;

/**
 * Inflate, reading chunk by chunk and cancelling as soon as the output passes `limit` bytes. The
 * input is a pull source of INFLATE_INPUT_CHUNK-byte slices, so the decompressor sees more input
 * only when its output has been read: work and memory stay bounded by the limit, not by what the
 * link would inflate to (a 2 MB link of zeros would be gigabytes).
 */
async function inflateRaw(bytes: Uint8Array, limit: number): Promise<InflateResult> {
  let offset = 0;
  const source = new ReadableStream<Uint8Array<ArrayBuffer>>(
    {
      pull(controller) {
        if (offset >= bytes.length) {
          controller.close();
          return;
        }
        const end = Math.min(bytes.length, offset + INFLATE_INPUT_CHUNK);
        controller.enqueue(bytes.slice(offset, end));
        offset = end;
      },
    },
    { highWaterMark: 0 },
  );
  const stream = source.pipeThrough(new DecompressionStream('deflate-raw'));
  const reader = stream.getReader();
  const chunks: Uint8Array[] = [];
  let total = 0;
  try {
    for (;;) {
      const { done, value } = await reader.read();
      if (done) break;
      total += value.length;
      if (total > limit) {
        reader.cancel().catch(() => undefined);
        return { ok: false, reason: 'too-large' };
      }
      chunks.push(value);
    }
  } catch {
    return { ok: false, reason: 'not-compressed' };
  }
  const out = new Uint8Array(total);
  let at = 0;
  for (const chunk of chunks) {
    out.set(chunk, at);
    at += chunk.length;
  }
  return { ok: true, bytes: out };
}

function writeLength(length: number, out: number[]): void {
  let rest = length;
  while (rest >= 0x80) {
    out.push((rest & 0x7f) | 0x80);
    rest = Math.floor(rest / 0x80);
  }
  out.push(rest);
}

/** Unsigned LEB128 at `offset`; null when the bytes end inside it or it exceeds 2³². */
function readLength(bytes: Uint8Array, offset: number): { value: number; next: number } | null {
  let value = 0;
  let factor = 1;
  for (let i = offset; i < bytes.length && i < offset + 5; i++) {
    const byte = bytes[i]!;
    value += (byte & 0x7f) * factor;
    if ((byte & 0x80) === 0) return { value, next: i + 1 };
    factor *= 0x80;
  }
  return null;
}

/**
 * Any text as link text, in the frame described above. `encodeScene` is this applied to the
 * scene's compact JSON; tests use it to build links of hostile content.
 */
export async function encodeText(text: string): Promise<string> {
  const utf8 = new TextEncoder().encode(text);
  const compressed = await deflateRaw(utf8);
  const header: number[] = [LINK_FORMAT];
  writeLength(compressed.length, header);
  const checksum = crc32(utf8);
  const framed = new Uint8Array(header.length + compressed.length + CRC_BYTES);
  framed.set(header, 0);
  framed.set(compressed, header.length);
  new DataView(framed.buffer).setUint32(header.length + compressed.length, checksum);
  return encodeBase64Url(framed);
}

/** The scene's text before compression: exact JSON of its compact form (this version's template). */
export const sceneToJsonText = (scene: Scene): string =>
  toJsonText(compact(scene, VERSION_FORMATS[SCENE_VERSION]!.template));

/**
 * A scene the app holds that breaks the schema (a bug upstream: the store takes any value). Its
 * link would not open, so none is made; the message names the field.
 */
export class InvalidSceneError extends Error {
  override readonly name = 'InvalidSceneError';
  constructor(
    message: string,
    /** The field, e.g. "objects[0].speed.keys[0].v". */
    readonly path: string,
  ) {
    super(message);
  }
}

/**
 * A scene as link text (base64url, no padding); `decodeScene` restores it exactly. The scene is
 * validated first, so every link made opens: an invalid scene rejects with InvalidSceneError.
 */
export async function encodeScene(scene: Scene): Promise<string> {
  const validated = validateScene(scene);
  if (!validated.ok) {
    const issue = validated.issues[0];
    throw new InvalidSceneError(`The scene cannot be shared: ${issue.message}.`, issue.path);
  }
  return encodeText(sceneToJsonText(scene));
}

const plural = (n: number, word: string): string => `${n} ${word}${n === 1 ? '' : 's'}`;

/**
 * Link text back to a scene, or the reason it cannot be one. Never throws; see SceneErrorCode
 * for every reason. Cost is linear in the text, bounded by MAX_LINK_CHARACTERS and
 * MAX_SCENE_BYTES.
 */
export async function decodeScene(text: string): Promise<DecodeResult> {
  try {
    return await decode(text);
  } catch (error) {
    // Unreachable by design (every step above returns its failure); kept so that a platform
    // surprise becomes a message, not a broken page.
    return sceneError('corrupted', `The link could not be read (${String(error)}).`);
  }
}

async function decode(text: string): Promise<DecodeResult> {
  if (text.length === 0) return sceneError('empty', 'The link has no scene in it.');
  if (text.length > MAX_LINK_CHARACTERS) {
    return sceneError(
      'too-large',
      `The link is too long to be a Motion Lab scene (${text.length} characters; at most ` +
        `${MAX_LINK_CHARACTERS}).`,
    );
  }
  const base64 = decodeBase64Url(text);
  if (!base64.ok) {
    return sceneError(
      'not-base64',
      `The link contains “${base64.character}” at position ${base64.position + 1}, which ` +
        'cannot be part of a Motion Lab scene link. Was it edited, or copied with extra text?',
    );
  }
  const bytes = base64.bytes;
  if (bytes.length === 0) return sceneError('truncated', cutOff('all of its data'));
  if (bytes[0] !== LINK_FORMAT) {
    return sceneError(
      'unknown-format',
      `The link is not in a format this Motion Lab knows (format ${bytes[0]}). It may come from ` +
        'a newer Motion Lab, or it was changed.',
    );
  }
  const length = readLength(bytes, 1);
  if (length === null) return sceneError('truncated', cutOff('most of its data'));
  const expected = length.next + length.value + CRC_BYTES;
  if (bytes.length < expected) {
    return sceneError('truncated', cutOff(plural(expected - bytes.length, 'byte')));
  }
  if (bytes.length > expected) {
    return sceneError(
      'corrupted',
      `The link is damaged: ${plural(bytes.length - expected, 'extra byte')} follow its data. ` +
        'Copy the link again.',
    );
  }
  const inflated = await inflateRaw(
    bytes.subarray(length.next, length.next + length.value),
    MAX_SCENE_BYTES,
  );
  if (!inflated.ok) {
    return inflated.reason === 'too-large'
      ? sceneError(
          'too-large',
          `The scene in the link is larger than ${MAX_SCENE_BYTES / 1024 / 1024} MiB once ` +
            'unpacked, more than Motion Lab opens.',
        )
      : sceneError(
          'not-compressed',
          'The link is damaged: its data cannot be decompressed. Copy the link again.',
        );
  }
  const checksum = new DataView(bytes.buffer, bytes.byteOffset + expected - CRC_BYTES).getUint32(0);
  if (crc32(inflated.bytes) !== checksum) {
    return sceneError(
      'corrupted',
      'The link is damaged: its data does not match its checksum (a character was changed). ' +
        'Copy the link again.',
    );
  }
  let sceneText: string;
  let value: unknown;
  try {
    sceneText = new TextDecoder('utf-8', { fatal: true }).decode(inflated.bytes);
    const shape = checkJsonShape(sceneText, SCENE_LIMITS.nestingDepth, SCENE_LIMITS.listItems);
    if (shape !== null) return shapeRefusal(shape);
    value = JSON.parse(sceneText);
  } catch (error) {
    return sceneError(
      'not-json',
      `The link does not hold scene data (${error instanceof Error ? error.message : 'not JSON'}).`,
    );
  }
  return readScene(value);
}

/** A link shorter than its header says was most likely cut off, but random text can look the same. */
function cutOff(missing: string): string {
  return (
    `The link is incomplete or damaged: it is missing ${missing} at the end. ` +
    'Copy the whole link again.'
  );
}

/**
 * Scene text nested deeper, or with a longer list, than any scene: refused before JSON.parse
 * recurses into it or builds its items.
 */
export const shapeRefusal = (
  problem: JsonShapeProblem,
): { readonly ok: false; readonly error: SceneError } =>
  sceneError(
    'invalid',
    problem === 'too-deep'
      ? `The scene is not valid: it nests lists and objects more than ` +
          `${SCENE_LIMITS.nestingDepth} levels deep (a Motion Lab scene needs 7).`
      : `The scene is not valid: it has a list of more than ${SCENE_LIMITS.listItems} items ` +
          `(the longest list a scene may have, its fit samples).`,
  );
