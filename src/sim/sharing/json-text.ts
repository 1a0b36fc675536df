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

/** What a JSON text's shape breaks, found before parsing it (see `checkJsonShape`). */
export type JsonShapeProblem = 'too-deep' | 'too-many-items';

/**
 * Whether JSON text nests lists and objects deeper than `maxDepth`, or has a list of more than
 * `maxItems` items, by one linear scan that skips strings (and the escapes in them). Run before
 * `JSON.parse`, which recurses once per level and builds every item: 1 MB of '[' took 146 ms to
 * refuse after parsing and 130,000 points 195 ms; the scan stops at the 17th '[' or the
 * (maxItems + 1)th item. Invalid JSON is not this function's business: it only counts brackets
 * and commas, so text it passes may still fail to parse.
 */
export function checkJsonShape(
  text: string,
  maxDepth: number,
  maxItems = Infinity,
): JsonShapeProblem | null {
  let depth = 0;
  let inString = false;
  // Per open level: is it a list, and how many commas it has had.
  const isList: boolean[] = [];
  const commas: number[] = [];
  for (let i = 0; i < text.length; i++) {
    const code = text.charCodeAt(i);
    if (inString) {
      if (code === BACKSLASH) i++;
      else if (code === QUOTE) inString = false;
    } else if (code === QUOTE) {
      inString = true;
    } else if (code === OPEN_BRACKET || code === OPEN_BRACE) {
      depth++;
      if (depth > maxDepth) return 'too-deep';
      isList[depth] = code === OPEN_BRACKET;
      commas[depth] = 0;
    } else if (code === CLOSE_BRACKET || code === CLOSE_BRACE) {
      depth--;
    } else if (code === COMMA && depth > 0 && isList[depth] === true) {
      // n commas separate n + 1 items.
      if (++commas[depth]! >= maxItems) return 'too-many-items';
    }
  }
  return null;
}

/** Whether JSON text nests lists and objects deeper than `maxDepth` (`checkJsonShape`). */
export const nestsDeeperThan = (text: string, maxDepth: number): boolean =>
  checkJsonShape(text, maxDepth) === 'too-deep';

const COMMA = 0x2c;
const QUOTE = 0x22;
const BACKSLASH = 0x5c;
const OPEN_BRACKET = 0x5b;
const CLOSE_BRACKET = 0x5d;
const OPEN_BRACE = 0x7b;
const CLOSE_BRACE = 0x7d;
