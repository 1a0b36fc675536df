/**
 * The orientation of an object that faces along its path with no roll: the lecture's "up vector
 * in the wy plane" frame, used when an object has no orientation keys.
 */
import { requireFiniteVec3 } from '../errors';
import type { Vec3 } from '../vector';
import type { Quaternion } from './quaternion';

/**
 * The rotation taking the body's forward axis +Z to the direction `forward` with no roll: a
 * pitch about X (tilting +Z up or down to the direction's elevation) followed by a yaw about Y
 * (turning it to the direction's heading), q = q_yaw · q_pitch, i.e. three.js's Euler order
 * 'YXZ' with roll 0. The body's X axis stays horizontal and its Y axis in the vertical plane of
 * the direction.
 *
 * Domain: any finite vector; its length does not matter (both angles come from atan2 of its
 * components). Degenerate input: for a vertical direction the heading is undefined and yaw 0 is
 * taken (the object faces straight up or down without turning); the zero vector gives the
 * identity. NaN or ±Infinity components raise a RangeError. Result: a unit quaternion [w, x, y, z],
 * exact up to round-off (a few ulps: two atan2, four sin/cos and one product).
 */
export function facingRotation(forward: Vec3): Quaternion {
  requireFiniteVec3(forward, 'forward');
  const horizontal = Math.sqrt(forward[0] * forward[0] + forward[2] * forward[2]);
  const pitch = Math.atan2(-forward[1], horizontal);
  const yaw = horizontal > 0 ? Math.atan2(forward[0], forward[2]) : 0;
  // The Hamilton product [cos(y/2), 0, sin(y/2), 0] · [cos(p/2), sin(p/2), 0, 0], multiplied out.
  const cy = Math.cos(yaw / 2);
  const sy = Math.sin(yaw / 2);
  const cp = Math.cos(pitch / 2);
  const sp = Math.sin(pitch / 2);
  return [cy * cp, cy * sp, sy * cp, -sy * sp];
}
