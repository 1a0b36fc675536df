/**
 * One cache for everything derived from a scene value. Scenes are immutable, so a derived datum
 * (a curve's parametrization, a fit, a key list in the core's form) is a function of the value
 * object itself: computed on first use, kept as long as the value is alive (a WeakMap, so
 * replaced values are collected), and shared by every layer and panel that asks.
 */

/**
 * `compute` cached per key object: the returned function calls `compute(key)` once per key and
 * then answers from the cache. The key must be immutable (a scene value or a part of one).
 */
export function memoPerValue<K extends object, V>(compute: (key: K) => V): (key: K) => V {
  const cache = new WeakMap<K, V>();
  return (key) => {
    if (cache.has(key)) return cache.get(key) as V;
    const value = compute(key);
    cache.set(key, value);
    return value;
  };
}
