/**
 * The preset surfaces, each with closed-form gradient and Hessian (derivatives by hand, checked
 * in the tests against the expression parser's forward-mode derivatives of the same formula):
 * - hills: f = Σᵢ hᵢ exp(−rᵢ²/(2wᵢ²)), rᵢ² = (x − aᵢ)² + (z − bᵢ)² (a negative h is a hollow);
 *   ∇f = −Σ gᵢ (x − aᵢ, z − bᵢ)/wᵢ², f_xx = Σ gᵢ((x − aᵢ)²/wᵢ⁴ − 1/wᵢ²), f_xz = Σ gᵢ(x − aᵢ)(z − bᵢ)/wᵢ⁴;
 * - saddle: f = k(x² − z²); ∇f = 2k(x, −z), H = (2k, 0, −2k);
 * - paraboloid: f = k(x² + z²); ∇f = 2k(x, z), H = (2k, 0, 2k);
 * - terrain: f = A sin(px) cos(qz); ∇f = (Ap cos px cos qz, −Aq sin px sin qz),
 *   H = (−Ap² sin px cos qz, −Apq cos px sin qz, −Aq² sin px cos qz).
 */
import { DEFAULT_BOUNDS, type HeightField, type SurfaceBounds } from './height-field';

export interface Hill {
  readonly x: number;
  readonly z: number;
  readonly height: number;
  readonly width: number;
}

export type SurfacePreset =
  | { readonly preset: 'hills'; readonly hills: readonly Hill[] }
  | { readonly preset: 'saddle'; readonly curvature: number }
  | { readonly preset: 'paraboloid'; readonly curvature: number }
  | {
      readonly preset: 'terrain';
      readonly amplitude: number;
      readonly frequencyX: number;
      readonly frequencyZ: number;
    };

/** Two hills with a valley between them: the example for plane cut vs valley vs geodesic. */
export const TWO_HILLS: SurfacePreset = {
  preset: 'hills',
  hills: [
    { x: -1, z: 0.3, height: 1.2, width: 0.8 },
    { x: 1.1, z: -0.2, height: 1, width: 0.7 },
  ],
};

export function createPresetSurface(
  spec: SurfacePreset,
  bounds: SurfaceBounds = DEFAULT_BOUNDS,
): HeightField {
  switch (spec.preset) {
    case 'hills': {
      const hills = spec.hills;
      const each = (
        x: number,
        z: number,
        visit: (g: number, dx: number, dz: number, w2: number) => void,
      ) => {
        for (const hill of hills) {
          const dx = x - hill.x;
          const dz = z - hill.z;
          const w2 = hill.width * hill.width;
          visit(hill.height * Math.exp(-(dx * dx + dz * dz) / (2 * w2)), dx, dz, w2);
        }
      };
      return {
        name: 'hills',
        bounds,
        height: (x, z) => {
          let sum = 0;
          each(x, z, (g) => (sum += g));
          return sum;
        },
        gradient: (x, z) => {
          let fx = 0;
          let fz = 0;
          each(x, z, (g, dx, dz, w2) => {
            fx -= (g * dx) / w2;
            fz -= (g * dz) / w2;
          });
          return [fx, fz];
        },
        hessian: (x, z) => {
          let fxx = 0;
          let fxz = 0;
          let fzz = 0;
          each(x, z, (g, dx, dz, w2) => {
            fxx += g * ((dx * dx) / (w2 * w2) - 1 / w2);
            fxz += (g * dx * dz) / (w2 * w2);
            fzz += g * ((dz * dz) / (w2 * w2) - 1 / w2);
          });
          return [fxx, fxz, fzz];
        },
      };
    }
    case 'saddle': {
      const k = spec.curvature;
      return {
        name: 'saddle',
        bounds,
        height: (x, z) => k * (x * x - z * z),
        gradient: (x, z) => [2 * k * x, -2 * k * z],
        hessian: () => [2 * k, 0, -2 * k],
      };
    }
    case 'paraboloid': {
      const k = spec.curvature;
      return {
        name: 'paraboloid',
        bounds,
        height: (x, z) => k * (x * x + z * z),
        gradient: (x, z) => [2 * k * x, 2 * k * z],
        hessian: () => [2 * k, 0, 2 * k],
      };
    }
    case 'terrain': {
      const { amplitude: a, frequencyX: p, frequencyZ: q } = spec;
      return {
        name: 'terrain',
        bounds,
        height: (x, z) => a * Math.sin(p * x) * Math.cos(q * z),
        gradient: (x, z) => [
          a * p * Math.cos(p * x) * Math.cos(q * z),
          -a * q * Math.sin(p * x) * Math.sin(q * z),
        ],
        hessian: (x, z) => [
          -a * p * p * Math.sin(p * x) * Math.cos(q * z),
          -a * p * q * Math.cos(p * x) * Math.sin(q * z),
          -a * q * q * Math.sin(p * x) * Math.cos(q * z),
        ],
      };
    }
  }
}
