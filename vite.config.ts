import { defineConfig, type Plugin } from 'vite';

/**
 * The Content-Security-Policy of the built page, as a meta tag (enough on any static host: a
 * course page, a USB stick, GitHub Pages, where no header can be set). The app runs no inline
 * script, so scripts and workers (the heavy-work worker is a file of the build) are 'self' only:
 * an injected <script> or on*= handler does not run. Styles are 'self' only too: the app's CSS is
 * files of the build, and what code sets at run time goes through the CSSOM (`style.setProperty`,
 * custom properties such as --swatch), which style-src does not govern; no <style> element, no
 * style="…" attribute (the CSP e2e test lists any violation, and checks that a <style> element
 * is refused while a constructed sheet in adoptedStyleSheets applies). CodeMirror (the script
 * panel, not loaded yet) styles itself through style-mod 4.1.5, which uses adoptedStyleSheets only
 * in a shadow root (`!root.head`) and writes a <style> element into a document: mount its
 * EditorView with `root: shadowRoot`, or its theme is refused under this policy.
 * Images allow data: and blob: (canvas read-backs, an exported
 * picture). No plugins, no foreign <base>, no form posts. `frame-ancestors` cannot be set from a
 * meta tag, and embedding is a feature anyway.
 */
export const CONTENT_SECURITY_POLICY = [
  "default-src 'self'",
  "script-src 'self'",
  "style-src 'self'",
  "img-src 'self' data: blob:",
  "worker-src 'self'",
  "connect-src 'self'",
  "object-src 'none'",
  "base-uri 'self'",
  "form-action 'none'",
].join('; ');

/**
 * Only in the build: the dev server injects styles and its client through inline code, which
 * this policy (rightly) refuses.
 */
const contentSecurityPolicy = (): Plugin => ({
  name: 'motion-lab-content-security-policy',
  apply: 'build',
  transformIndexHtml: () => [
    {
      tag: 'meta',
      attrs: { 'http-equiv': 'Content-Security-Policy', content: CONTENT_SECURITY_POLICY },
      injectTo: 'head-prepend',
    },
  ],
});

// Relative base: the build works from any static host subpath (a course page, a USB stick).
export default defineConfig({
  base: './',
  plugins: [contentSecurityPolicy()],
  server: { host: '127.0.0.1', port: 5173 },
  preview: { host: '127.0.0.1', port: 4173 },
  build: {
    target: 'es2022',
    chunkSizeWarningLimit: 800,
  },
  worker: { format: 'es' },
});
