/**
 * Every cap of a scene in one place, each with the reason for its value. The schema (schema.ts)
 * enforces them, the UI reads them for its own input limits, and `precheckCounts` refuses a list
 * over its cap before a single item is validated (a hostile 130 000-point list costs a length
 * check, not 130 000 item checks).
 *
 * The caps are a work budget: every valid scene must open with its first frame within 3 s on a
 * 2-core machine with software WebGL, and no main-thread task after it may take over 200 ms
 * (issue 13). The costs quoted were measured in Node 20 on this machine while it was idle
 * (`npm run bench -- limits` repeats them: bench/limits.ts); the end-to-end figures of the
 * largest scene each cap allows, in Chromium, are in bench/results/limits.json.
 */

export const SCENE_LIMITS = {
  curves: 32,
  /**
   * Points of one curve. The costliest family, Catmull–Rom, builds the arc-length table of 1,000
   * points in ~70 ms and draws its 8,192 line samples in ~10 ms: one edit of such a curve (a
   * drag step) stays well under the 200 ms task budget.
   */
  pointsPerCurve: 1000,
  /**
   * Points of all curves together. 32 curves of 1,000 points took 9.5–14.9 s to a first frame
   * (one 5–8.8 s task, issue 13); the first frame builds every curve, ~70–80 ms of arc-length
   * table and line per 1,000 Catmull–Rom points in Node, so 4,000 points in all keep the curve
   * work near 0.3 s on top of the empty page (bench/results/limits.json has the browser figures).
   */
  totalPoints: 4000,
  /**
   * Control points of a curve drawn as one Bézier (mode 'single', degree = points − 1). De
   * Casteljau costs O(n²) per point and the line takes 48 samples per segment, so drawing costs
   * O(n³): in Node on an idle machine degree 40 measured 12 ms (line) + 2 ms (arc length),
   * degree 80 already 95 ms, and degree 999 froze the tab (8.2 s for its arc length alone). 41 points
   * (degree 40, ~14 ms per edit) keep a drag at about 70 edits per second; above it the curve must be piecewise cubic (`canBeSingleBezier`).
   */
  singleBezierPoints: 41,
  objects: 128,
  speedKeys: 1000,
  orientationKeys: 1000,
  /**
   * Speed and orientation keys of all objects together. 128 objects × 60 keys with trails
   * started in 3.8 s with a 2.3 s task and ran at ~1.3 fps (issue 13; the sim part 0.5 s in
   * Node). Half of that (128 × 31) is the largest scene allowed; its figures are in
   * bench/results/limits.json.
   */
  totalKeys: 4000,
  fitSamples: 2000,
  /**
   * Control points of a fit. 2,000 samples × 1,000 control points took 65 s, most of it the
   * condition number by a full SVD; κ now comes from an O(n²) estimate (core/fitting/
   * condition-estimate.ts: 1–18 ms at n = 200), which leaves the dense Householder QR, ≈ 2mn²
   * flops at ~0.5 GFlop/s here: 2,000 × 200 takes 0.3 s, 2,000 × 400 1.1 s.
   */
  fitControlPoints: 200,
  /**
   * samples × controlPoints² of a fit: 3·10⁷ (QR ≈ 6·10⁷ flops, ~120 ms; the whole fit
   * ≤ ~170 ms measured, e.g. 750 × 200 or 2,000 × 122), so a refit stays under the 200 ms task
   * budget even on the main thread. Off the main thread (src/sim/work) it could be larger.
   */
  fitWork: 3e7,
  beads: 2000,
  titleCharacters: 200,
  nameCharacters: 200,
  notesCharacters: 5000,
  fpsMin: 1,
  fpsMax: 240,
  framesMin: 1,
  framesMax: 100_000,
  orderMin: 2,
  orderMax: 10,
  /**
   * |coordinate| bound in scene units. Far beyond any drawn scene, and small enough that squared
   * lengths and sums of many of them stay far from overflow (1e12 · 1e3 ≪ 1.8e308).
   */
  coordinate: 1e6,
  /** |v| bound of a speed key (path fractions per timeline): a key 1e6 times the mean speed. */
  speedKeyVelocity: 1e6,
  /** |y| bound of a CSS cubic-bezier control point; CSS allows any y, no ease needs more. */
  cssBezierY: 1e3,
  /**
   * Deepest nesting of lists and objects in scene text. A valid scene nests 7 deep (scene →
   * objects → object → orientation → keys → key → q); 16 leaves room for later versions, and a
   * linear pre-scan refuses 1 MB of '[' before JSON.parse recurses into it.
   */
  nestingDepth: 16,
  /**
   * Items of any one list in scene text, checked by the same pre-scan: the longest list a scene
   * may hold is the fit's samples (2,000); a longer one is refused before JSON.parse builds it.
   */
  listItems: 2000,
  // ---- frames and cameras (issue 10) ----
  /**
   * Cameras of a scene. Each is evaluated every frame (one COI and one frame) and drawn as a
   * frustum; only one view is rendered at a time, so the count bounds evaluation and drawing,
   * not rendering. Eight covers every comparison the lecture makes (three COI modes side by side).
   */
  cameras: 8,
  /** Tilt keys of one object: a roll curve needs a handful; 100 keeps a link small. */
  tiltKeys: 100,
  /**
   * Equal arc-length steps of one frame-lab method. The lab's data for four methods along a
   * 1,000-point Catmull-Rom took 105-480 ms at 1,024 steps and 90-220 ms at 512 in Node on this
   * machine at load 10-14 (npx tsx, three runs each; part of it is the fixed cost of checking
   * 999 joints for curvature jumps): 512 keeps a lab edit near the 200 ms task budget. The
   * examples use 96.
   */
  frameLabSteps: 512,
  /** Points averaged by a barycenter COI: each is one u(s) query per frame. */
  barycenterPoints: 32,
  /** Field of view of a camera, degrees (a pinhole camera between a long lens and a fisheye). */
  fovMin: 5,
  fovMax: 150,
  /** Damping time (seconds to close 99% of the offset): longer than any timeline is pointless. */
  dampingMax: 60,
  // ---- captured motion and surfaces (issue 11) ----
  /**
   * Samples of a capture kept in the scene (imported or recorded). 2,000 is the pre-scan's list
   * cap (listItems), so a scene file holding them opens again; a link carries at most 1,000
   * (sim/capture CAPTURE_LINK_SAMPLE_LIMIT), beyond which the panel offers the scene as a file.
   * Smoothing 2,000 samples: three-point ~30 ms, Gaussian ~55 ms, B-spline (40 control points)
   * ~0.6 s on this machine under load (npx tsx, 2 cores at load ~15): the B-spline row is the
   * slow one.
   */
  captureSamples: 2000,
  /** Generated samples (rate × duration + 1): the same budget as kept samples. */
  generatedSamples: 2000,
  /** Smoothers compared at once: each is a line in 3D, a row and a plot series. */
  smoothers: 6,
  /** Characters of a surface formula (it travels in the link). */
  expressionCharacters: 200,
  /** Hills of a 'hills' surface (each is one Gaussian per height evaluation). */
  hills: 8,
  /**
   * Grid vertices per side for the greedy walk and the heat geodesic. surfacePaths on two hills
   * took 0.3–0.5 s at 32, 48 and 64 per side on this machine under load (the RK4 descent and
   * plane cut are a fixed part of it); 48 it is. They are computed on the main thread once per
   * surface value (one task of that size after each edit of the surface or A/B; moving them to
   * the heavy-work worker is still to do).
   */
  surfaceGrid: 48,
  /** Half-size of a surface's ground rectangle (|x|, |z| at most this). */
  surfaceExtent: 50,
} as const;

export type SceneLimits = typeof SCENE_LIMITS;

/**
 * Whether a curve of `points` control points may be drawn as one Bézier (mode 'single'). The UI
 * calls this before offering or applying "Bézier (one curve)" and, when false, keeps or switches
 * to piecewise cubic with `singleBezierMessage(points)`.
 */
export const canBeSingleBezier = (spec: { readonly points: readonly unknown[] }): boolean =>
  spec.points.length <= SCENE_LIMITS.singleBezierPoints;

/** The sentence to show when a curve is too long for one Bézier. */
export const singleBezierMessage = (points: number): string =>
  `One Bézier curve of ${points} points would have degree ${points - 1}; at most ` +
  `${SCENE_LIMITS.singleBezierPoints} points (degree ${SCENE_LIMITS.singleBezierPoints - 1}) ` +
  'draw at interactive speed. Use piecewise cubic Bézier for longer curves.';
