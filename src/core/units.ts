/**
 * Branded numbers for the quantities the lecture warns are easy to confuse. A brand costs nothing
 * at run time; it makes passing an arc length where a curve parameter is expected a type error.
 *
 * - `Parameter`: the curve parameter u (dimensionless, usually in [0, 1]).
 * - `ArcLength`: distance s travelled along the curve, in scene units.
 * - `Seconds` versus `Frame`: time t versus frame number; `frameToSeconds` converts.
 * - `Radians` versus `Degrees`.
 */
declare const brand: unique symbol;
type Brand<T, B extends string> = T & { readonly [brand]: B };

/**
 * The curve parameter u. Its brand is optional, unlike the others: a plain number (a literal,
 * `i / n`, the result of arithmetic) is a parameter, so the hundreds of places that compute a u
 * need no conversion, while every other brand carries a different required value under the same
 * key and is refused. So `curve.point(s)` with s an `ArcLength` (or `Seconds`, `Radians`, …) is a
 * compile error, the lecture's central confusion caught by the type checker; a `Parameter` is
 * still refused where an `ArcLength` is expected. tests/core/curves/parameter-brand.test.ts keeps
 * it so (`@ts-expect-error` lines checked by `tsc -p tsconfig.json`).
 */
export type Parameter = number & { readonly [brand]?: 'Parameter' };
export type ArcLength = Brand<number, 'ArcLength'>;
export type Seconds = Brand<number, 'Seconds'>;
export type Frame = Brand<number, 'Frame'>;
export type Radians = Brand<number, 'Radians'>;
export type Degrees = Brand<number, 'Degrees'>;

export const parameter = (u: number): Parameter => u as Parameter;
export const arcLength = (s: number): ArcLength => s as ArcLength;
export const seconds = (t: number): Seconds => t as Seconds;
export const frame = (f: number): Frame => f as Frame;
export const radians = (a: number): Radians => a as Radians;
export const degrees = (a: number): Degrees => a as Degrees;

export const toRadians = (a: Degrees): Radians => ((a * Math.PI) / 180) as Radians;
export const toDegrees = (a: Radians): Degrees => ((a * 180) / Math.PI) as Degrees;
export const frameToSeconds = (f: Frame, fps: number): Seconds => (f / fps) as Seconds;
export const secondsToFrame = (t: Seconds, fps: number): Frame => (t * fps) as Frame;
