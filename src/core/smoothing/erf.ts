/**
 * The error function erf(x) = (2/√π) ∫₀ˣ e^(−t²) dt, for the Gaussian kernel's cell integrals.
 * |x| < 2: the Maclaurin series Σ (−1)ⁿ x^(2n+1)/(n!(2n+1)) (terms fall below 1e-17 of the sum by
 * n ≈ 35; the largest term is below e^(x²) ≈ 55, so ≲ 1e-14 absolute error from cancellation).
 * |x| ≥ 2: erfc by the continued fraction (A&S 7.1.14, Lentz's evaluation), relative error
 * ≲ 1e-15, then erf = 1 − erfc. Odd in x; erf(±∞) = ±1.
 * @internal
 */
export function erf(x: number): number {
  if (x < 0) return -erf(-x);
  if (x >= 2) return 1 - erfcLarge(x);
  const x2 = x * x;
  let term = x;
  let sum = x;
  for (let n = 1; n < 60; n++) {
    term *= -x2 / n;
    const contribution = term / (2 * n + 1);
    sum += contribution;
    if (Math.abs(contribution) < 1e-17 * Math.abs(sum)) break;
  }
  return (2 / Math.sqrt(Math.PI)) * sum;
}

/** erfc(x), x ≥ 2: e^(−x²)/√π · 1/(x + (1/2)/(x + 1/(x + (3/2)/(x + …)))). */
function erfcLarge(x: number): number {
  if (x > 27) return 0;
  // Lentz's method on the continued fraction x + K(n/2 / x).
  const tiny = 1e-300;
  let f = x;
  let c = x;
  let d = 0;
  for (let n = 1; n < 300; n++) {
    const a = n / 2;
    d = x + a * d;
    d = Math.abs(d) < tiny ? tiny : d;
    c = x + a / c;
    c = Math.abs(c) < tiny ? tiny : c;
    d = 1 / d;
    const delta = c * d;
    f *= delta;
    if (Math.abs(delta - 1) < 1e-16) break;
  }
  return Math.exp(-x * x) / (Math.sqrt(Math.PI) * f);
}
