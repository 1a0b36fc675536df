/**
 * Captured motion from a CSV text (pasted or dropped): rows of `t, x, y, z`, optionally followed
 * by an orientation `qw, qx, qy, qz`. Parsed by papaparse (quoting, delimiter detection — comma,
 * semicolon, tab — and unterminated quotes handled by a well-kept parser, not a split on ",").
 *
 * Like the scene codec this refuses politely and never throws: every bad row is dropped with a
 * problem naming its line (1-based, as an editor shows it) and what is wrong, and every other row
 * is kept. Problems found:
 * - a cell that is not a finite number ("NaN", "abc", "", "Infinity");
 * - a missing column (fewer cells than the columns in use);
 * - a time before the previous kept sample's (times not increasing);
 * - a duplicate time (equal to the previous kept sample's; the first one is kept);
 * - an orientation of length 0 (it stands for no rotation);
 * - a row the CSV parser could not read (an unterminated quote).
 * Columns: a first row of names (any order, case-insensitive, `time` for `t` accepted) selects
 * them; without one, the order is t, x, y, z[, qw, qx, qy, qz] and the first data row decides
 * whether orientations are present (8 or more cells). Blank lines are skipped silently.
 * Orientations are normalized (a capture's quaternions drift from unit length by rounding).
 */
import Papa from 'papaparse';
import type { Quaternion } from '../../core/rotation/quaternion';
import type { Vec3 } from '../../core/vector';

export interface CsvProblem {
  /** 1-based line of the text. */
  readonly line: number;
  readonly message: string;
}

export interface ImportedCapture {
  readonly times: readonly number[];
  readonly points: readonly Vec3[];
  /** One per sample when the file has orientation columns, else null. */
  readonly orientations: readonly Quaternion[] | null;
  readonly problems: readonly CsvProblem[];
  /** Whether the first row was a header of column names. */
  readonly header: boolean;
  /** Rows read (kept + dropped; blank lines and the header not counted). */
  readonly rows: number;
}

const POSITION_COLUMNS = ['t', 'x', 'y', 'z'] as const;
const ORIENTATION_COLUMNS = ['qw', 'qx', 'qy', 'qz'] as const;
type Column = (typeof POSITION_COLUMNS)[number] | (typeof ORIENTATION_COLUMNS)[number];

const ALIASES: Readonly<Record<string, Column>> = { time: 't', w: 'qw' };

/** Column → cell index, from a header row; null when the row is not a header. */
function readHeader(cells: readonly string[]): Map<Column, number> | null {
  const known = new Set<string>([...POSITION_COLUMNS, ...ORIENTATION_COLUMNS]);
  const map = new Map<Column, number>();
  cells.forEach((cell, index) => {
    const name = cell.trim().toLowerCase();
    const column = (known.has(name) ? name : ALIASES[name]) as Column | undefined;
    if (column && !map.has(column)) map.set(column, index);
  });
  const looksNumeric = cells.some((c) => c.trim() !== '' && Number.isFinite(Number(c)));
  return !looksNumeric && POSITION_COLUMNS.every((c) => map.has(c)) ? map : null;
}

function defaultColumns(width: number): Map<Column, number> {
  const names: Column[] = [...POSITION_COLUMNS, ...(width >= 8 ? ORIENTATION_COLUMNS : [])];
  return new Map(names.map((name, index) => [name, index]));
}

const formatNumber = (t: number) => String(Number(t.toPrecision(12)));

/** Parses the text; see the module comment for what is kept and what is reported. */
export function importCaptureCsv(text: string): ImportedCapture {
  const normalized = text.replace(/\r\n?/g, '\n');
  // Line number of each character offset: count the line breaks before a row's start.
  const lineStarts: number[] = [0];
  for (let i = 0; i < normalized.length; i++) if (normalized[i] === '\n') lineStarts.push(i + 1);
  const lineOf = (offset: number): number => {
    let low = 0;
    let high = lineStarts.length - 1;
    while (low < high) {
      const middle = (low + high + 1) >> 1;
      if (lineStarts[middle]! <= offset) low = middle;
      else high = middle - 1;
    }
    return low + 1;
  };

  const problems: CsvProblem[] = [];
  const times: number[] = [];
  const points: Vec3[] = [];
  const orientations: Quaternion[] = [];
  let columns: Map<Column, number> | null = null;
  let header = false;
  let rows = 0;
  let previousTime = -Infinity;
  let previousLine = 0;
  let rowStart = 0;

  Papa.parse<string[]>(normalized, {
    newline: '\n',
    skipEmptyLines: false,
    step: (result) => {
      const start = rowStart;
      rowStart = result.meta.cursor;
      // The row begins at its first character, after any line break the cursor stopped on.
      let first = start;
      while (normalized[first] === '\n' && first < rowStart) first++;
      const line = lineOf(first);
      const cells = result.data;
      if (cells.length === 1 && cells[0]!.trim() === '') return;
      if (result.errors.length > 0) {
        rows++;
        problems.push({ line, message: `cannot read the row: ${result.errors[0]!.message}` });
        return;
      }
      if (columns === null) {
        const named = readHeader(cells);
        if (named) {
          columns = named;
          header = true;
          return;
        }
        columns = defaultColumns(cells.length);
      }
      rows++;
      const withOrientation = columns.has('qw');
      const needed: readonly Column[] = withOrientation
        ? [...POSITION_COLUMNS, ...ORIENTATION_COLUMNS]
        : POSITION_COLUMNS;
      const values = new Map<Column, number>();
      for (const column of needed) {
        const index = columns.get(column);
        const cell = index === undefined ? undefined : cells[index];
        if (cell === undefined) {
          problems.push({
            line,
            message: `missing column ${column} (${cells.length} values, ${needed.length} needed)`,
          });
          return;
        }
        const value = cell.trim() === '' ? Number.NaN : Number(cell.trim());
        if (!Number.isFinite(value)) {
          problems.push({ line, message: `${column} is not a number: "${cell.trim()}"` });
          return;
        }
        values.set(column, value);
      }
      const t = values.get('t')!;
      if (t === previousTime) {
        problems.push({
          line,
          message: `duplicate time ${formatNumber(t)} (line ${previousLine} has it; that one is kept)`,
        });
        return;
      }
      if (t < previousTime) {
        problems.push({
          line,
          message: `time ${formatNumber(t)} is before the previous sample's ${formatNumber(previousTime)} (line ${previousLine}): times must increase`,
        });
        return;
      }
      if (withOrientation) {
        const q = ORIENTATION_COLUMNS.map((c) => values.get(c)!);
        const length = Math.hypot(q[0]!, q[1]!, q[2]!, q[3]!);
        if (!(length > 0)) {
          problems.push({ line, message: 'orientation qw, qx, qy, qz has length 0' });
          return;
        }
        orientations.push([q[0]! / length, q[1]! / length, q[2]! / length, q[3]! / length]);
      }
      times.push(t);
      points.push([values.get('x')!, values.get('y')!, values.get('z')!]);
      previousTime = t;
      previousLine = line;
    },
  });
  const withOrientation = (columns as Map<Column, number> | null)?.has('qw') ?? false;
  return {
    times,
    points,
    orientations: withOrientation ? orientations : null,
    problems,
    header,
    rows,
  };
}

/** The problems as one message for the panel ("line 3: x is not a number: "abc""). */
export function describeProblems(problems: readonly CsvProblem[], limit = 10): string {
  const shown = problems.slice(0, limit).map((p) => `line ${p.line}: ${p.message}`);
  if (problems.length > limit) shown.push(`… and ${problems.length - limit} more`);
  return shown.join('\n');
}

/** A capture as CSV text with a header (the file the app offers for download), round-trips. */
export function formatCaptureCsv(capture: {
  readonly times: readonly number[];
  readonly points: readonly Vec3[];
  readonly orientations?: readonly Quaternion[] | null;
}): string {
  const withOrientation = Boolean(capture.orientations);
  const fields = withOrientation
    ? [...POSITION_COLUMNS, ...ORIENTATION_COLUMNS]
    : [...POSITION_COLUMNS];
  const data = capture.times.map((t, i) => [
    t,
    ...capture.points[i]!,
    ...(withOrientation ? capture.orientations![i]! : []),
  ]);
  return Papa.unparse({ fields, data }, { newline: '\n' }) + '\n';
}

/**
 * Samples a link may carry. A sample costs ~40 characters of CSV (t, x, y, z at full precision)
 * and noisy digits compress poorly (~2× by deflate), so 1,000 samples are ~20 kB of link text:
 * within what browsers and chat apps pass on intact (Chromium accepts 2 MB, but many sharing
 * surfaces cut links near 32 k). Beyond it the app offers the scene as a file instead.
 */
export const CAPTURE_LINK_SAMPLE_LIMIT = 1000;

export function captureFitsInLink(samples: number): {
  readonly fits: boolean;
  readonly message: string | null;
} {
  return samples <= CAPTURE_LINK_SAMPLE_LIMIT
    ? { fits: true, message: null }
    : {
        fits: false,
        message: `${samples} samples are more than a link carries (${CAPTURE_LINK_SAMPLE_LIMIT}): download the scene as a file to share it`,
      };
}
