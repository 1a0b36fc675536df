/** Small geometries shared by the orientation pictures. */
import { BufferAttribute, BufferGeometry } from 'three';

/**
 * A great circle of radius `radius` about the origin in the plane normal to axis `normal`
 * (0: the yz plane, 1: xz, 2: xy), as the vertices of a LineLoop.
 */
export function circleGeometry(normal: 0 | 1 | 2, radius = 1, segments = 72): BufferGeometry {
  const positions = new Float32Array(segments * 3);
  for (let i = 0; i < segments; i++) {
    const angle = (2 * Math.PI * i) / segments;
    const a = radius * Math.cos(angle);
    const b = radius * Math.sin(angle);
    positions.set(normal === 0 ? [0, a, b] : normal === 1 ? [a, 0, b] : [a, b, 0], 3 * i);
  }
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new BufferAttribute(positions, 3));
  return geometry;
}
