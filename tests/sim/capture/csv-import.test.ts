import { describe, expect, it } from 'vitest';
import {
  CAPTURE_LINK_SAMPLE_LIMIT,
  captureFitsInLink,
  describeProblems,
  formatCaptureCsv,
  importCaptureCsv,
} from '../../../src/sim/capture';

describe('importCaptureCsv', () => {
  it('keeps the good rows of a file with two bad ones and names their lines', () => {
    const text = ['t,x,y,z', '0,0,0,0', '0.1,1,abc,0', '0.2,2,0,0', '0.3,3,0', '0.4,4,0,0'].join(
      '\n',
    );
    const result = importCaptureCsv(text);
    expect(result.header).toBe(true);
    expect(result.times).toEqual([0, 0.2, 0.4]);
    expect(result.points).toEqual([
      [0, 0, 0],
      [2, 0, 0],
      [4, 0, 0],
    ]);
    expect(result.problems).toEqual([
      { line: 3, message: 'y is not a number: "abc"' },
      { line: 5, message: 'missing column z (3 values, 4 needed)' },
    ]);
    expect(describeProblems(result.problems)).toBe(
      'line 3: y is not a number: "abc"\nline 5: missing column z (3 values, 4 needed)',
    );
    expect(result.rows).toBe(5);
  });

  it('reports times that go back and duplicate times, keeping the first', () => {
    const text = '0,0,0,0\n1,1,0,0\n1,9,9,9\n0.5,5,5,5\n2,2,0,0\n';
    const result = importCaptureCsv(text);
    expect(result.header).toBe(false);
    expect(result.times).toEqual([0, 1, 2]);
    expect(result.problems.map((p) => p.line)).toEqual([3, 4]);
    expect(result.problems[0]!.message).toMatch(/duplicate time 1 \(line 2/);
    expect(result.problems[1]!.message).toMatch(
      /time 0.5 is before the previous sample's 1 \(line 2\)/,
    );
  });

  it('reads NaN, Infinity and empty cells as problems, not numbers', () => {
    const result = importCaptureCsv('0,NaN,0,0\n1,Infinity,0,0\n2,,0,0\n3,1,1,1');
    expect(result.times).toEqual([3]);
    expect(result.problems.map((p) => [p.line, p.message])).toEqual([
      [1, 'x is not a number: "NaN"'],
      [2, 'x is not a number: "Infinity"'],
      [3, 'x is not a number: ""'],
    ]);
  });

  it('counts lines past blank lines, CRLF breaks and quoted cells', () => {
    const text = 'time;X;Y;Z\r\n\r\n0;"1.5";2;3\r\n\r\n1;x;2;3\r\n';
    const result = importCaptureCsv(text);
    expect(result.points).toEqual([[1.5, 2, 3]]);
    expect(result.problems).toEqual([{ line: 5, message: 'x is not a number: "x"' }]);
  });

  it('maps named columns in any order and normalizes orientations', () => {
    const text = 'qw,qx,qy,qz,z,y,x,t\n2,0,0,0,3,2,1,0\n0,0,0,0,0,0,0,1\n0,0,0,4,0,0,0,2';
    const result = importCaptureCsv(text);
    expect(result.points).toEqual([
      [1, 2, 3],
      [0, 0, 0],
    ]);
    expect(result.orientations).toEqual([
      [1, 0, 0, 0],
      [0, 0, 0, 1],
    ]);
    expect(result.problems).toEqual([
      { line: 3, message: 'orientation qw, qx, qy, qz has length 0' },
    ]);
  });

  it('takes eight unnamed columns as t, x, y, z, qw, qx, qy, qz', () => {
    const result = importCaptureCsv('0,1,2,3,1,0,0,0\n1,1,2,3,0,1,0,0');
    expect(result.orientations).toEqual([
      [1, 0, 0, 0],
      [0, 1, 0, 0],
    ]);
  });

  it('reports an unterminated quote as an unreadable row', () => {
    const result = importCaptureCsv('0,0,0,0\n1,"1,0,0\n');
    expect(result.times).toEqual([0]);
    expect(result.problems[0]).toMatchObject({ line: 2 });
    expect(result.problems[0]!.message).toMatch(/cannot read the row/);
  });

  it('round-trips what formatCaptureCsv writes', () => {
    const capture = {
      times: [0, 0.0333333333333, 1e-9 + 1],
      points: [
        [0.1, -2.5e-7, 3],
        [1, 2, 3],
        [Math.PI, Math.E, -0],
      ] as const,
      orientations: [
        [1, 0, 0, 0],
        [0, 1, 0, 0],
        [0, 0, 0.6, 0.8],
      ] as const,
    };
    const back = importCaptureCsv(formatCaptureCsv(capture));
    expect(back.problems).toEqual([]);
    expect(back.times).toEqual(capture.times);
    expect(back.points).toEqual([
      [0.1, -2.5e-7, 3],
      [1, 2, 3],
      [Math.PI, Math.E, 0],
    ]);
    expect(back.orientations).toEqual(capture.orientations);
  });

  it('never throws on arbitrary text', () => {
    for (const text of ['', '\n\n', '"', 'a,b,c', ',,,,', '1', 't,x,y,z']) {
      const result = importCaptureCsv(text);
      expect(result.points.length).toBe(0);
    }
  });
});

describe('captureFitsInLink', () => {
  it('says when a capture is too large for a link', () => {
    expect(captureFitsInLink(CAPTURE_LINK_SAMPLE_LIMIT).fits).toBe(true);
    const big = captureFitsInLink(CAPTURE_LINK_SAMPLE_LIMIT + 1);
    expect(big.fits).toBe(false);
    expect(big.message).toMatch(/download the scene as a file/);
  });
});
