/** Paths on a surface: the lecture's "Path along a surface" and a geodesic beyond it. */
export * from './height-field';
export * from './presets';
export * from './expression';
export * from './surface-spec';
export * from './grid';
export * from './plane-cut';
export * from './steepest-descent';
export * from './grid-descent';
export * from './heat-geodesic';
export * from './surface-frame';
export * from './surface-paths';
