/**
 * The location hash of a shared scene and the embed snippet. The scene lives in the hash, not the
 * query string, so no server ever sees it:
 *
 *   #s=<encoded scene>&embed=1&frame=42
 *
 * `s` is the codec's base64url text; `embed=1` shows only the canvas and the timeline; `frame`
 * opens at that frame. Unknown parameters are ignored, so later flags do not break old pages.
 */

export interface LinkState {
  /** The encoded scene (codec.ts), or null when the hash has none. */
  readonly scene: string | null;
  readonly embed: boolean;
  /** The frame to open at, a whole number ≥ 0, or null. */
  readonly frame: number | null;
}

function decodeComponent(text: string): string {
  try {
    return decodeURIComponent(text);
  } catch {
    return text;
  }
}

/** Read `#s=…&embed=1&frame=N` (the leading '#' is optional). Never throws. */
export function parseHash(hash: string): LinkState {
  const body = hash.startsWith('#') ? hash.slice(1) : hash;
  let scene: string | null = null;
  let embed = false;
  let frame: number | null = null;
  for (const part of body.split('&')) {
    const equals = part.indexOf('=');
    const key = equals < 0 ? part : part.slice(0, equals);
    const value = equals < 0 ? '' : decodeComponent(part.slice(equals + 1));
    if (key === 's') scene = value;
    else if (key === 'embed') embed = equals < 0 || value === '1' || value === 'true';
    else if (key === 'frame' && /^\d{1,9}$/.test(value)) frame = Number(value);
  }
  return { scene, embed, frame };
}

/** The hash for a state, with its '#': `#s=…`, then `&embed=1` and `&frame=N` when set. */
export function buildHash(state: {
  readonly scene: string;
  readonly embed?: boolean;
  readonly frame?: number | null;
}): string {
  let hash = `#s=${state.scene}`;
  if (state.embed === true) hash += '&embed=1';
  const frame = state.frame;
  if (frame !== undefined && frame !== null && Number.isInteger(frame) && frame >= 0) {
    hash += `&frame=${frame}`;
  }
  return hash;
}

/** `url` with `embed=1` in its hash (the scene and other flags kept). */
export function embedUrl(url: string): string {
  const cut = url.indexOf('#');
  const base = cut < 0 ? url : url.slice(0, cut);
  const state = parseHash(cut < 0 ? '' : url.slice(cut));
  if (state.scene === null) return `${base}#embed=1`;
  return base + buildHash({ ...state, scene: state.scene, embed: true });
}

/** Text for an HTML attribute value in double quotes: & < > " ' escaped. */
export function escapeAttribute(text: string): string {
  return text
    .replace(/&/g, '&amp;')
    .replace(/</g, '&lt;')
    .replace(/>/g, '&gt;')
    .replace(/"/g, '&quot;')
    .replace(/'/g, '&#39;');
}

export interface EmbedOptions {
  /** The iframe's accessible title; the scene's title is a good one. */
  readonly title?: string;
  readonly width?: number;
  readonly height?: number;
}

/**
 * The `<iframe>` snippet that embeds the scene at `url` (its hash gets `embed=1`). Every value is
 * escaped, so a scene title with quotes or a script tag stays text inside the attribute.
 */
export function buildEmbedCode(url: string, options: EmbedOptions = {}): string {
  const width = Math.round(options.width ?? 800);
  const height = Math.round(options.height ?? 500);
  const title = options.title?.trim() ? options.title : 'Motion Lab scene';
  return (
    `<iframe src="${escapeAttribute(embedUrl(url))}" width="${width}" height="${height}" ` +
    `title="${escapeAttribute(title)}" style="border: 0" loading="lazy" ` +
    `allow="fullscreen; clipboard-write" allowfullscreen></iframe>`
  );
}
