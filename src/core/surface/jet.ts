/**
 * Second-order forward-mode automatic differentiation in two variables (x, z): a jet carries a
 * value with its exact gradient and Hessian, [v, v_x, v_z, v_xx, v_xz, v_zz], and each operation
 * applies the chain rule to all of them (Griewank & Walther, Evaluating Derivatives, 2nd ed.,
 * §13: univariate Taylor propagation). Exact up to rounding — no step size, unlike finite
 * differences. For g(a) of one jet:      v = g, ∇ = g′∇a, H = g″∇a∇aᵀ + g′Ha;
 * for g(a, b) of two:  ∇ = g_a∇a + g_b∇b, H = g_aHa + g_bHb + g_aa∇a∇aᵀ + g_bb∇b∇bᵀ
 *                           + g_ab(∇a∇bᵀ + ∇b∇aᵀ).
 * @internal
 */
export type Jet = readonly [number, number, number, number, number, number];

export const constantJet = (v: number): Jet => [v, 0, 0, 0, 0, 0];
export const variableX = (x: number): Jet => [x, 1, 0, 0, 0, 0];
export const variableZ = (z: number): Jet => [z, 0, 1, 0, 0, 0];

export const isConstantJet = (a: Jet): boolean =>
  a[1] === 0 && a[2] === 0 && a[3] === 0 && a[4] === 0 && a[5] === 0;

/** g(a) given g(v), g′(v), g″(v). */
export function unary(a: Jet, g: number, g1: number, g2: number): Jet {
  const [, ax, az, axx, axz, azz] = a;
  return [
    g,
    g1 * ax,
    g1 * az,
    g2 * ax * ax + g1 * axx,
    g2 * ax * az + g1 * axz,
    g2 * az * az + g1 * azz,
  ];
}

/** g(a, b) given g and its partials g_a, g_b, g_aa, g_ab, g_bb. */
export function binary(
  a: Jet,
  b: Jet,
  g: number,
  ga: number,
  gb: number,
  gaa: number,
  gab: number,
  gbb: number,
): Jet {
  const [, ax, az, axx, axz, azz] = a;
  const [, bx, bz, bxx, bxz, bzz] = b;
  return [
    g,
    ga * ax + gb * bx,
    ga * az + gb * bz,
    ga * axx + gb * bxx + gaa * ax * ax + gbb * bx * bx + 2 * gab * ax * bx,
    ga * axz + gb * bxz + gaa * ax * az + gbb * bx * bz + gab * (ax * bz + bx * az),
    ga * azz + gb * bzz + gaa * az * az + gbb * bz * bz + 2 * gab * az * bz,
  ];
}

export const addJets = (a: Jet, b: Jet): Jet => [
  a[0] + b[0],
  a[1] + b[1],
  a[2] + b[2],
  a[3] + b[3],
  a[4] + b[4],
  a[5] + b[5],
];

export const subtractJets = (a: Jet, b: Jet): Jet => [
  a[0] - b[0],
  a[1] - b[1],
  a[2] - b[2],
  a[3] - b[3],
  a[4] - b[4],
  a[5] - b[5],
];

export const negateJet = (a: Jet): Jet => [-a[0], -a[1], -a[2], -a[3], -a[4], -a[5]];

export const multiplyJets = (a: Jet, b: Jet): Jet => binary(a, b, a[0] * b[0], b[0], a[0], 0, 1, 0);

export function divideJets(a: Jet, b: Jet): Jet {
  const r = 1 / b[0];
  return multiplyJets(a, unary(b, r, -r * r, 2 * r * r * r));
}

/** a^b: a constant integer-free exponent uses the power rule (defined for a < 0 too). */
export function powerJets(a: Jet, b: Jet): Jet {
  const v = a[0];
  if (isConstantJet(b)) {
    const c = b[0];
    const g = v ** c;
    const g1 = c === 0 ? 0 : c * v ** (c - 1);
    const g2 = c === 0 || c === 1 ? 0 : c * (c - 1) * v ** (c - 2);
    return unary(a, g, g1, g2);
  }
  const c = b[0];
  const g = v ** c;
  const log = Math.log(v);
  return binary(
    a,
    b,
    g,
    c * v ** (c - 1),
    g * log,
    c * (c - 1) * v ** (c - 2),
    v ** (c - 1) * (1 + c * log),
    g * log * log,
  );
}
