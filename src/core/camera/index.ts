/**
 * Cameras on a path with a center of interest (the lecture's "Camera path following: center of
 * interest"): the camera frame from w = COI − POS and an up reference, the COI modes, damping and
 * the fly-near measure. See the "Cameras" section of src/core/README.md.
 */
export * from './camera-frame';
export * from './center-of-interest';
export * from './damping';
export * from './angular-speed';
export * from './camera-on-path';
