/**
 * The schema of the scene's motion script (`ScriptSpec`): its source, at most as long as the
 * parser accepts. The source is text only; it is compiled (never run) by sim/script.
 */
import * as v from 'valibot';
import { KEYFRAME_LIMITS } from '../inbetween/limits';

export const ScriptSpecSchema = v.pipe(
  v.object({
    source: v.pipe(
      v.string('must be text'),
      v.maxLength(
        KEYFRAME_LIMITS.scriptCharacters,
        `must be at most ${KEYFRAME_LIMITS.scriptCharacters} characters long`,
      ),
    ),
  }),
  v.readonly(),
);
