/**
 * A seeded pseudo-random generator, so a link (seed + settings) reproduces a generated capture
 * exactly on every machine: mulberry32 (Tommy Ettinger, public domain; 32-bit state, period 2³²,
 * passes gjrand/PractRand to 2³² outputs — ample for captures of ≤ 10⁶ samples), uniform doubles
 * in [0, 1) with 32 random bits, and standard normal deviates by the Box–Muller transform
 * (Box & Muller 1958), both outputs of a pair used. Only integer arithmetic (Math.imul) and
 * Math.log/cos/sin: identical sequences in every JavaScript engine up to the last bits of the
 * transcendental functions.
 */
export interface Random {
  /** Uniform in [0, 1). */
  uniform(): number;
  /** Standard normal N(0, 1). */
  normal(): number;
}

/** A generator seeded by any 32-bit integer (other numbers are truncated to 32 bits). */
export function createRandom(seed: number): Random {
  let state = seed >>> 0;
  let spare: number | null = null;
  const uniform = (): number => {
    state = (state + 0x6d2b79f5) >>> 0;
    let t = state;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
  const normal = (): number => {
    if (spare !== null) {
      const value = spare;
      spare = null;
      return value;
    }
    // 1 − u ∈ (0, 1] keeps the logarithm finite.
    const radius = Math.sqrt(-2 * Math.log(1 - uniform()));
    const angle = 2 * Math.PI * uniform();
    spare = radius * Math.sin(angle);
    return radius * Math.cos(angle);
  };
  return { uniform, normal };
}
