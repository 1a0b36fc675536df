/**
 * Colours and names of the orientation views, shared by the 3D layer (ghosts, sphere traces, the
 * S³ picture) and the orientation panel (legend, plots), so a colour means one method everywhere.
 * Plain data: no three.js here, the panel imports it too.
 */
import type { OrientationMethod } from '../scene';

/** The methods drawn as ghosts beside the object: the lecture's comparison, lerp vs slerp. */
export const GHOST_METHODS = ['lerp', 'nlerp', 'slerp'] as const;
export type GhostMethod = (typeof GHOST_METHODS)[number];

/** Every method in the order the panel lists it. */
export const ORIENTATION_METHODS: readonly OrientationMethod[] = [
  'lerp',
  'nlerp',
  'slerp',
  'squad',
  'bezier',
];

/** CSS colours, '#rrggbb', chosen to stay apart for the common colour-vision deficiencies. */
export const METHOD_COLORS: Readonly<Record<OrientationMethod, string>> = {
  lerp: '#e69f00',
  nlerp: '#cc79a7',
  slerp: '#0072b2',
  squad: '#009e73',
  bezier: '#56b4e9',
};

export const METHOD_LABELS: Readonly<Record<OrientationMethod, string>> = {
  lerp: 'lerp',
  nlerp: 'nlerp',
  slerp: 'slerp',
  squad: 'squad',
  bezier: 'Bézier',
};

/** One line per method, in the lecture's words, for the legend and the method selector. */
export const METHOD_DESCRIPTIONS: Readonly<Record<OrientationMethod, string>> = {
  lerp: 'straight line between the quaternions: leaves the unit sphere, the ghost shrinks by |q|²',
  nlerp: 'lerp, then normalized: back on the sphere, but not at constant speed',
  slerp: 'along the great arc of the sphere at constant speed; a chain of slerps has kinks at keys',
  squad: 'Shoemake’s squad: a smooth (C¹) curve through the keys',
  bezier: 'quaternion Bézier by de Casteljau with slerp: smooth (C¹) through the keys',
};

/** Body axes x, y, z: the usual red, green, blue. */
export const AXIS_COLORS = ['#e03c31', '#3aa655', '#2f6fdb'] as const;
export const AXIS_NAMES = ['x', 'y', 'z'] as const;
