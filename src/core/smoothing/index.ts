/** Smoothing captured paths: the lecture's "Smoothing paths" and the filters around it. */
export * from './samples';
export * from './fir';
export * from './linear-smoothing';
export * from './three-point-average';
export * from './five-point-cubic';
export * from './savitzky-golay';
export * from './kernels';
export * from './convolution';
export * from './bspline-approximation';
export * from './one-euro';
export * from './orientation';
export * from './metrics';
export * from './random';
export * from './capture-generator';
export * from './smoother';
