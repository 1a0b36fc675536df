/**
 * The script lesson scenes (issue 12): each is a script and the scene it compiles to, written out
 * so the first page does not load the parser (tests/sim/script/samples.test.ts compiles every
 * script against its scene and checks that it gives the same scene).
 */
import type { Scene } from '../scene';

/** The lecture's ease example ("accelerate till frame 20, constant speed till 35, decelerate till 60"). */
export const LECTURE_EASE_SCRIPT = `# The lecture's ease: accelerate till frame 20, cruise till 35, decelerate till 60.
scene 60 frames at 30 fps
actor Ball is object "Object 1"
Ball {
  follow curve 1 from 0 to 60
  accelerate until 20, cruise, decelerate from 35
  trail on
}
`;

/** A ball bouncing along a path of shrinking hops (curve 1), easing in and out, with its trail. */
export const BOUNCING_BALL_SCRIPT = `# A ball bounces along the hops of curve 1, easing in and out.
scene 90 frames at 30 fps
actor Ball is object "Ball"
Ball {
  follow curve 1 from 0 to 90 ease sine
  trail on
}
`;

export const withScript = (scene: Scene, source: string): Scene => ({
  ...scene,
  script: { source },
});
