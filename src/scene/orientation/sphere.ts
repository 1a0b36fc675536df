/**
 * The body axes on the unit sphere: the tips of the object's rotated x, y and z axes R(q)·eᵢ trace
 * curves on S² as the orientation is interpolated over the whole timeline. A slerp between two
 * keys traces circular arcs; a chain of slerps shows corners at the keys; squad and Bézier round
 * them off. The current axes are drawn from the centre with a dot at each tip, and the keys'
 * tips as larger dots.
 *
 * Everything is built at unit radius inside `group`; the caller scales and places the group.
 */
import {
  BufferAttribute,
  BufferGeometry,
  Color,
  DynamicDrawUsage,
  Group,
  InstancedMesh,
  Line,
  LineBasicMaterial,
  LineLoop,
  LineSegments,
  Matrix4,
  Mesh,
  MeshBasicMaterial,
  Quaternion as ThreeQuaternion,
  SphereGeometry,
  Vector3,
} from 'three';
import type { Quaternion } from '../../sim/scene';
import { circleGeometry } from './geometry';
import { AXIS_COLORS } from '../../sim/orientation/palette';
import { toThreeQuaternion } from '../three-adapter';

/** Most keys whose tips are drawn (the schema allows 1000 keys; tips beyond this are skipped). */
const MAX_KEY_TIPS = 300;

export interface AxisSphere {
  readonly group: Group;
  /**
   * The orientation at each sample of the timeline (unit quaternions) and at the keys, and a
   * path to compare with (the slerp chain beside squad or Bézier: its corners at the keys against
   * their smooth turns), drawn faint; null for none.
   */
  setPath(
    samples: readonly Quaternion[],
    keys: readonly Quaternion[],
    comparison?: readonly Quaternion[] | null,
  ): void;
  /** The orientation now. */
  setCurrent(q: Quaternion): void;
  /** The traces of the x, y and z axis tips, unit radius, in the group's frame (tests read them). */
  readonly traces: readonly Line[];
  dispose(): void;
}

const BASIS = [new Vector3(1, 0, 0), new Vector3(0, 1, 0), new Vector3(0, 0, 1)] as const;
const rotation = new ThreeQuaternion();
const tip = new Vector3();
const matrix = new Matrix4();

export function createAxisSphere(): AxisSphere {
  const group = new Group();
  group.name = 'orientation-axis-sphere';
  const disposables: { dispose(): void }[] = [];
  const own = <T extends { dispose(): void }>(thing: T): T => {
    disposables.push(thing);
    return thing;
  };

  const shell = new Mesh(
    own(new SphereGeometry(1, 32, 16)),
    own(
      new MeshBasicMaterial({
        color: 0x8fa3b8,
        transparent: true,
        opacity: 0.1,
        depthWrite: false,
      }),
    ),
  );
  group.add(shell);
  const circleMaterial = own(
    new LineBasicMaterial({ color: 0x8fa3b8, transparent: true, opacity: 0.6 }),
  );
  for (const plane of [0, 1, 2] as const) {
    group.add(new LineLoop(own(circleGeometry(plane)), circleMaterial));
  }

  const traces: Line[] = [];
  const comparisons: Line[] = [];
  const tipDots: Mesh[] = [];
  const dotGeometry = own(new SphereGeometry(0.045, 12, 8));
  const keyGeometry = own(new SphereGeometry(0.06, 12, 8));
  const keyDots: InstancedMesh[] = [];
  const currentAxes = new BufferGeometry();
  own(currentAxes);
  currentAxes.setAttribute('position', new BufferAttribute(new Float32Array(18), 3));
  const axisColors: number[] = [];
  AXIS_COLORS.forEach((css, axis) => {
    const color = new Color(css);
    axisColors.push(color.r, color.g, color.b, color.r, color.g, color.b);
    const material = own(new LineBasicMaterial({ color }));
    const geometry = own(new BufferGeometry());
    geometry.setAttribute('position', new BufferAttribute(new Float32Array(0), 3));
    const trace = new Line(geometry, material);
    trace.name = `orientation-trace-${'xyz'[axis]}`;
    traces.push(trace);
    const faint = own(new LineBasicMaterial({ color, transparent: true, opacity: 0.35 }));
    const comparisonGeometry = own(new BufferGeometry());
    comparisonGeometry.setAttribute('position', new BufferAttribute(new Float32Array(0), 3));
    const comparison = new Line(comparisonGeometry, faint);
    comparison.name = `orientation-trace-chain-${'xyz'[axis]}`;
    comparison.visible = false;
    comparisons.push(comparison);
    group.add(comparison);
    const dotMaterial = own(new MeshBasicMaterial({ color }));
    const dot = new Mesh(dotGeometry, dotMaterial);
    tipDots.push(dot);
    const keys = new InstancedMesh(keyGeometry, dotMaterial, MAX_KEY_TIPS);
    keys.count = 0;
    own(keys);
    keyDots.push(keys);
    group.add(trace, dot, keys);
  });
  currentAxes.setAttribute('color', new BufferAttribute(new Float32Array(axisColors), 3));
  group.add(new LineSegments(currentAxes, own(new LineBasicMaterial({ vertexColors: true }))));

  return {
    group,
    traces,
    setPath(samples, keys, comparison = null) {
      traces.forEach((trace, axis) => {
        writeTips(trace, samples, axis);
        const faint = comparisons[axis]!;
        faint.visible = comparison !== null;
        if (comparison !== null) writeTips(faint, comparison, axis);
        const dots = keyDots[axis]!;
        dots.count = Math.min(keys.length, MAX_KEY_TIPS);
        for (let i = 0; i < dots.count; i++) {
          tip.copy(BASIS[axis]!).applyQuaternion(toThreeQuaternion(keys[i]!, rotation));
          dots.setMatrixAt(i, matrix.makeTranslation(tip.x, tip.y, tip.z));
        }
        dots.instanceMatrix.needsUpdate = true;
        dots.computeBoundingSphere();
      });
    },
    setCurrent(q) {
      const positions = currentAxes.getAttribute('position') as BufferAttribute;
      toThreeQuaternion(q, rotation);
      BASIS.forEach((axis, i) => {
        tip.copy(axis).applyQuaternion(rotation);
        positions.setXYZ(2 * i, 0, 0, 0);
        positions.setXYZ(2 * i + 1, tip.x, tip.y, tip.z);
        tipDots[i]!.position.copy(tip);
      });
      positions.needsUpdate = true;
    },
    dispose() {
      for (const thing of disposables) thing.dispose();
    },
  };
}

/** The tips R(q)·e_axis of `samples` as the vertices of `line`. */
function writeTips(line: Line, samples: readonly Quaternion[], axis: number): void {
  const positions = new Float32Array(samples.length * 3);
  samples.forEach((q, i) => {
    tip.copy(BASIS[axis]!).applyQuaternion(toThreeQuaternion(q, rotation));
    positions[3 * i] = tip.x;
    positions[3 * i + 1] = tip.y;
    positions[3 * i + 2] = tip.z;
  });
  const attribute = new BufferAttribute(positions, 3);
  attribute.setUsage(DynamicDrawUsage);
  line.geometry.setAttribute('position', attribute);
  line.geometry.computeBoundingSphere();
}
