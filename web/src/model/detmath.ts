// Sine and cosine that give the same bits in every JavaScript engine. Math.sin and Math.cos are
// not required to be correctly rounded, and Node's V8 and the browser's differ in the last bit on
// some arguments; numbers that feed the simulation (a profile's sampled heights) must not. Only
// +, -, * and Math.round are used: IEEE 754 fixes their results. fdlibm's kernel polynomials on
// [-pi/4, pi/4] after a Cody-Waite reduction by pi/2 (accurate to about 1 ulp for |x| < 1e5).

const PIO2_1 = 1.57079632673412561417e0; // first 33 bits of pi/2
const PIO2_1T = 6.07710050650619224932e-11; // pi/2 - PIO2_1
const INV_PIO2 = 6.36619772367581382433e-1;

function kernelSin(x: number): number {
  const z = x * x;
  const r = 8.33333333332248946124e-3 + z * (-1.98412698298579493134e-4 + z * (2.75573137070700676789e-6 + z * (-2.50507602534068634195e-8 + z * 1.58969099521155010221e-10)));
  return x + x * z * (-1.66666666666666324348e-1 + z * r);
}

function kernelCos(x: number): number {
  const z = x * x;
  const r = z * (4.16666666666666019037e-2 + z * (-1.38888888888741095749e-3 + z * (2.48015872894767294178e-5 + z * (-2.75573143513906633035e-7 + z * (2.08757232129817482790e-9 + z * -1.13596475577881948265e-11)))));
  const hz = 0.5 * z;
  const w = 1 - hz;
  return w + (1 - w - hz + z * r);
}

function reduce(x: number): [number, number] {
  const k = Math.round(x * INV_PIO2);
  return [(x - k * PIO2_1) - k * PIO2_1T, ((k % 4) + 4) % 4];
}

export function detSin(x: number): number {
  const [r, q] = reduce(x);
  return q === 0 ? kernelSin(r) : q === 1 ? kernelCos(r) : q === 2 ? -kernelSin(r) : -kernelCos(r);
}

export function detCos(x: number): number {
  const [r, q] = reduce(x);
  return q === 0 ? kernelCos(r) : q === 1 ? -kernelSin(r) : q === 2 ? -kernelCos(r) : kernelSin(r);
}
