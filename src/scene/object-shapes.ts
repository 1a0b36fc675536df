/**
 * Geometry of the moving objects, built once. Each shape's local frame is the lecture's (u, v, w)
 * frame of a moving object: +Z is w (the direction of travel), +Y is v (up), +X is u. The arrow
 * carries a fin on +Y so roll is visible, and the plane has wings along ±X.
 */
import {
  BoxGeometry,
  BufferGeometry,
  ConeGeometry,
  CylinderGeometry,
  Float32BufferAttribute,
} from 'three';
import { mergeGeometries } from 'three/addons/utils/BufferGeometryUtils.js';
import type { ObjectShape } from '../sim/scene';

/** An arrow one unit long pointing along +Z, with a small fin on +Y. */
function arrowGeometry(): BufferGeometry {
  const shaft = new CylinderGeometry(0.07, 0.07, 0.65, 12)
    .rotateX(Math.PI / 2)
    .translate(0, 0, -0.175);
  const head = new ConeGeometry(0.2, 0.35, 16).rotateX(Math.PI / 2).translate(0, 0, 0.325);
  const fin = new BoxGeometry(0.025, 0.22, 0.3).translate(0, 0.13, -0.3);
  const merged = mergeGeometries([shaft, head, fin]);
  shaft.dispose();
  head.dispose();
  fin.dispose();
  return merged;
}

function boxGeometry(): BufferGeometry {
  return new BoxGeometry(0.5, 0.3, 0.8);
}

/** A paper plane: two triangular wings and a keel, nose along +Z. */
function planeGeometry(): BufferGeometry {
  const nose = [0, 0, 0.5];
  const tail = [0, 0, -0.5];
  const left = [-0.45, 0.05, -0.5];
  const right = [0.45, 0.05, -0.5];
  const keel = [0, -0.18, -0.5];
  const triangles = [nose, left, tail, nose, tail, right, nose, tail, keel];
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new Float32BufferAttribute(triangles.flat(), 3));
  geometry.computeVertexNormals();
  return geometry;
}

export function shapeGeometry(shape: ObjectShape): BufferGeometry {
  switch (shape) {
    case 'arrow':
      return arrowGeometry();
    case 'box':
      return boxGeometry();
    case 'plane':
      return planeGeometry();
  }
}

export const OBJECT_SHAPES: readonly ObjectShape[] = ['arrow', 'box', 'plane'];
