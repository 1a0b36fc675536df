/**
 * Caps of the keyframes part of a scene, with their reasons (the scene-wide caps are in
 * ../limits.ts). Costs from `npm run bench -- inbetween` in Node on this 2-core machine under load:
 * resample + align of two closed 1,000-point shapes 6.1 ms; building a Reeves network with 8
 * moving points at 400 samples 1.9 ms and 60 of its inbetweens another 1.9 ms.
 */
export const KEYFRAME_LIMITS = {
  /** Key shapes in a scene: one per frame of a long timeline is more than any drawing needs. */
  keys: 64,
  /**
   * Points of one key shape: as a curve's (1,000). Resampling and aligning two such shapes took
   * 6.1 ms, so a drag of one point redraws every onion skin within a frame budget.
   */
  pointsPerKey: 1000,
  /** Points of all key shapes together: 64 × 1,000 would be 64 resamples per edit; 8,000 is 8. */
  totalKeyPoints: 8000,
  /** Moving points of a scene (8 per pair in the bench cost 1.9 ms to build). */
  movingPoints: 32,
  /** Via points of one moving point's path. */
  viaPoints: 16,
  /** Inbetween samples: the resample count (400 in the bench; 1,000 as the key points). */
  samples: { min: 4, max: 1000 },
  /** Onion skins on each side of the frame: each is one inbetween drawn. */
  onionSkins: 12,
  /** A script's characters: the parser's own cap (sim/script MAX_SCRIPT_LENGTH). */
  scriptCharacters: 100_000,
} as const;
