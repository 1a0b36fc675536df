import { describe, expect, it } from 'vitest';
import { squareStarKeyframes } from '../../../src/sim/inbetween/samples';
import { inbetweenAt } from '../../../src/sim/inbetween/evaluate';
import {
  activeKeyIndex,
  hitTest,
  keyframesPicture,
  planeTransform,
  snap,
} from '../../../src/ui/inbetween/model';

describe('the Keyframes view model', () => {
  it('the plane transform maps (−6, 6) to the top-left corner and back exactly', () => {
    const t = planeTransform(360);
    expect(t.toCanvas([-6, 6])).toEqual([0, 0]);
    expect(t.toCanvas([0, 0])).toEqual([180, 180]);
    expect(t.toPlane(t.toCanvas([1.5, -2.25]))).toEqual([1.5, -2.25]);
  });

  it('hit testing takes the nearest point within the radius, else null', () => {
    const t = planeTransform(360);
    const points = [
      [0, 0],
      [0.2, 0],
    ] as const;
    expect(hitTest(points, [186, 180], t)).toBe(1);
    expect(hitTest(points, [250, 250], t)).toBeNull();
  });

  it('the picture holds one onion skin per count and pair, faint by the faintness, and the core’s inbetween', () => {
    const spec = squareStarKeyframes('aligned');
    const picture = keyframesPicture(spec, 30);
    const onion = picture.strokes.filter((s) => s.role === 'onion');
    expect(onion).toHaveLength(4);
    expect(onion[0]!.alpha).toBeCloseTo(0.4, 12);
    const now = picture.strokes.find((s) => s.role === 'inbetween')!;
    expect(now.points).toEqual(inbetweenAt(spec, 30).points);
    expect(picture.status).toMatch(/50% of pair 1.*least squares/);
  });

  it('Reeves sample: two moving paths, two via handles, and their path lengths in the status', () => {
    const picture = keyframesPicture(squareStarKeyframes('reeves'), 30);
    expect(picture.strokes.filter((s) => s.role === 'moving-path')).toHaveLength(2);
    expect(picture.viaHandles.map((h) => h.point)).toEqual([
      [0, -3.5],
      [0.5, 3.5],
    ]);
    expect(picture.status).toMatch(/Moving point 1: path [\d.]+ units/);
  });

  it('handles show only on the key at the current frame', () => {
    const spec = squareStarKeyframes('aligned');
    expect(keyframesPicture(spec, 0).handles).toHaveLength(4);
    expect(keyframesPicture(spec, 30).handles).toEqual([]);
    expect(activeKeyIndex(spec, 59)).toBe(0);
    expect(activeKeyIndex(spec, 60)).toBe(1);
  });

  it('snap rounds to 0.01', () => {
    expect(snap([1.234, -5.678])).toEqual([1.23, -5.68]);
  });
});
