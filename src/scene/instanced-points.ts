/**
 * A growable set of same-sized markers at given centres, drawn as one InstancedMesh (one draw call
 * however many). Used for the beads and for the fit layer's samples and control points. The
 * centres are kept in doubles so tests can check spacing to the core's own bounds; `place` writes
 * the instance matrices for a marker radius (which follows the camera, see screen-scale.ts).
 */
import {
  DynamicDrawUsage,
  InstancedMesh,
  Matrix4,
  MeshLambertMaterial,
  Quaternion,
  Vector3,
  type BufferGeometry,
  type Group,
} from 'three';
import type { Vec3 } from '../core/vector';

const matrix = new Matrix4();
const position = new Vector3();
const scale = new Vector3();
const identity = new Quaternion();

export class InstancedPoints {
  mesh: InstancedMesh;
  /** Centres as drawn, x, y, z per marker (only the first `count` are in use). */
  centres = new Float64Array(0);
  count = 0;
  readonly #parent: Group;
  #geometry: BufferGeometry;
  readonly #material: MeshLambertMaterial;
  readonly #name: string;

  constructor(parent: Group, geometry: BufferGeometry, color: string, name: string, capacity = 16) {
    this.#parent = parent;
    this.#geometry = geometry;
    this.#material = new MeshLambertMaterial({ color });
    this.#name = name;
    this.mesh = this.#create(capacity);
  }

  #create(capacity: number): InstancedMesh {
    const mesh = new InstancedMesh(this.#geometry, this.#material, capacity);
    mesh.instanceMatrix.setUsage(DynamicDrawUsage);
    mesh.name = this.#name;
    mesh.count = 0;
    // Instances span the whole scene; the mesh's own bounds would be the unit marker.
    mesh.frustumCulled = false;
    this.#parent.add(mesh);
    return mesh;
  }

  /** Swaps the marker shape; positions are rewritten by the next `place`. */
  setGeometry(geometry: BufferGeometry): void {
    if (geometry === this.#geometry) return;
    this.#geometry = geometry;
    this.mesh.geometry = geometry;
  }

  /** Sets the centres; the mesh grows (doubling) when there are more than it holds. */
  setCentres(points: readonly Vec3[]): void {
    if (points.length > this.mesh.instanceMatrix.count) {
      this.#parent.remove(this.mesh);
      this.mesh.dispose();
      this.mesh = this.#create(Math.max(points.length, this.mesh.instanceMatrix.count * 2));
    }
    if (this.centres.length < points.length * 3) this.centres = new Float64Array(points.length * 3);
    points.forEach((p, i) => this.centres.set(p, i * 3));
    this.count = points.length;
  }

  /** Writes the instance matrices for markers of world radius `radius`. */
  place(radius: number): void {
    const c = this.centres;
    scale.set(radius, radius, radius);
    for (let i = 0; i < this.count; i += 1) {
      position.set(c[i * 3]!, c[i * 3 + 1]!, c[i * 3 + 2]!);
      this.mesh.setMatrixAt(i, matrix.compose(position, identity, scale));
    }
    this.mesh.count = this.count;
    this.mesh.instanceMatrix.needsUpdate = true;
  }

  /** The centres as tuples (copies; for tests and the benchmark). */
  positions(): Vec3[] {
    const out: Vec3[] = [];
    for (let i = 0; i < this.count; i += 1) {
      out.push([this.centres[i * 3]!, this.centres[i * 3 + 1]!, this.centres[i * 3 + 2]!]);
    }
    return out;
  }

  dispose(): void {
    this.mesh.dispose();
    this.#material.dispose();
  }
}
