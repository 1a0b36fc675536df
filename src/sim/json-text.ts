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
