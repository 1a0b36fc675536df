/**
 * The colours of the lecture's first picture, shared by the 3D bead layer and the arc-length
 * panel's legend and plots, so a colour means one bead set everywhere. Plain data: CSS colours
 * '#rrggbb', chosen to stay apart for colour-blind eyes.
 */

/** Beads at equal steps of the curve parameter (Δu): warm orange. */
export const EQUAL_U_COLOR = '#e8771a';
/** Beads at equal steps of arc length (Δs): blue. */
export const EQUAL_S_COLOR = '#1f77d0';
