// The built site's Content-Security-Policy, in one place: vite.config.ts writes it into index.html
// as a <meta> tag (in force on any static host) and sends it as a header from `vite preview`
// (headers also cover the workers, which a document's <meta> policy does not reach). See README,
// "Hosting", for serving it as a header elsewhere.
//   - scripts, workers, wasm and model files: this origin only; no inline script, no eval;
//     'wasm-unsafe-eval' is what compiling the simulation's WebAssembly needs, and nothing more;
//   - styles from the site's own stylesheet (no inline <style> or style attributes);
//   - images: the site, plus data: URIs (the favicon and the select arrow) and blob: (downloads).
export const CONTENT_SECURITY_POLICY = [
  "default-src 'self'",
  "script-src 'self' 'wasm-unsafe-eval'",
  "worker-src 'self'",
  "style-src 'self'",
  "img-src 'self' data: blob:",
  "connect-src 'self'",
  "object-src 'none'",
  "base-uri 'self'",
  "form-action 'none'",
].join('; ');
