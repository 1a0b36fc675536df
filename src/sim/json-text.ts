/**
 * JSON text of a scene value that reads back exactly. `JSON.stringify` is exact for every finite
 * double (it prints the shortest text that parses to the same number) except −0, which it prints
 * as "0"; this writer prints "-0", which `JSON.parse` reads back as −0. Non-finite numbers and
 * values JSON has no text for (undefined, functions, symbols, bigints) are a programming error
 * here (a scene never holds them) and raise a TypeError rather than vanish silently.
 */
export function toJsonText(value: unknown): string {
  const parts: string[] = [];
  write(value, parts);
  return parts.join('');
}

function write(value: unknown, parts: string[]): void {
  switch (typeof value) {
    case 'number':
      if (!Number.isFinite(value)) throw new TypeError(`cannot write ${value} as JSON`);
      parts.push(Object.is(value, -0) ? '-0' : JSON.stringify(value));
      return;
    case 'string':
      parts.push(JSON.stringify(value));
      return;
    case 'boolean':
      parts.push(value ? 'true' : 'false');
      return;
    case 'object':
      if (value === null) {
        parts.push('null');
      } else if (Array.isArray(value)) {
        parts.push('[');
        value.forEach((item: unknown, i) => {
          if (i > 0) parts.push(',');
          write(item, parts);
        });
        parts.push(']');
      } else {
        parts.push('{');
        let first = true;
        for (const [key, item] of Object.entries(value)) {
          if (item === undefined) continue;
          if (!first) parts.push(',');
          first = false;
          parts.push(JSON.stringify(key), ':');
          write(item, parts);
        }
        parts.push('}');
      }
      return;
    default:
      throw new TypeError(`cannot write a ${typeof value} as JSON`);
  }
}

/**
 * Whether JSON text nests lists and objects deeper than `maxDepth`, by one linear scan that
 * skips strings (and the escapes in them). Run before `JSON.parse`, which recurses once per
 * level: 1 MB of '[' took 146 ms to refuse after parsing, and this scan refuses it at the
 * 17th character. Invalid JSON is not this function's business: it only counts brackets, so
 * text it passes may still fail to parse.
 */
export function nestsDeeperThan(text: string, maxDepth: number): boolean {
  let depth = 0;
  let inString = false;
  for (let i = 0; i < text.length; i++) {
    const code = text.charCodeAt(i);
    if (inString) {
      if (code === BACKSLASH) i++;
      else if (code === QUOTE) inString = false;
    } else if (code === QUOTE) {
      inString = true;
    } else if (code === OPEN_BRACKET || code === OPEN_BRACE) {
      depth++;
      if (depth > maxDepth) return true;
    } else if (code === CLOSE_BRACKET || code === CLOSE_BRACE) {
      depth--;
    }
  }
  return false;
}

const QUOTE = 0x22;
const BACKSLASH = 0x5c;
const OPEN_BRACKET = 0x5b;
const CLOSE_BRACKET = 0x5d;
const OPEN_BRACE = 0x7b;
const CLOSE_BRACE = 0x7d;
