// The downhill simplex method of Nelder and Mead (1965), with the usual coefficients (reflection 1,
// expansion 2, contraction 1/2, shrink 1/2): derivative-free minimization, as a simulated run's
// cost has no gradient to offer. Written here because the kept JavaScript package for it (fmin)
// fails its shrink step in ES modules in its current release (an undeclared loop variable) and its
// older one pulls a bundler and a test runner in as runtime dependencies.

export interface SimplexOptions {
  /** Iterations at most (each evaluates f once or twice, a shrink n more times). */
  iterations: number;
  /** The first simplex: x0 moved by this much along each axis. */
  step: number;
  /** Stops when the simplex's values are within this of each other. */
  tolerance?: number;
}

export function nelderMead(f: (x: number[]) => number, x0: readonly number[], o: SimplexOptions): { x: number[]; fx: number } {
  const n = x0.length;
  const points = [x0.slice(), ...x0.map((_, i) => x0.map((v, k) => (k === i ? v + o.step : v)))];
  const values = points.map((p) => f(p));
  const along = (a: number[], b: number[], s: number) => a.map((v, k) => v + s * (b[k] - v));
  for (let it = 0; it < o.iterations; it++) {
    const order = points.map((_, i) => i).sort((a, b) => values[a] - values[b]);
    const [best, worst, second] = [order[0], order[n], order[n - 1]];
    if (Math.abs(values[worst] - values[best]) <= (o.tolerance ?? 1e-9)) break;
    const centroid = x0.map((_, k) => order.slice(0, n).reduce((s, i) => s + points[i][k], 0) / n);
    const reflected = along(centroid, points[worst], -1);
    const fr = f(reflected);
    if (fr < values[best]) {
      const expanded = along(centroid, points[worst], -2);
      const fe = f(expanded);
      [points[worst], values[worst]] = fe < fr ? [expanded, fe] : [reflected, fr];
    } else if (fr < values[second]) {
      [points[worst], values[worst]] = [reflected, fr];
    } else {
      const outside = fr < values[worst];
      const contracted = along(centroid, outside ? reflected : points[worst], 0.5);
      const fc = f(contracted);
      if (fc < (outside ? fr : values[worst])) [points[worst], values[worst]] = [contracted, fc];
      else for (const i of order.slice(1)) {
        points[i] = along(points[best], points[i], 0.5);
        values[i] = f(points[i]);
      }
    }
  }
  const i = values.indexOf(Math.min(...values));
  return { x: points[i], fx: values[i] };
}
