/**
 * The site's Content-Security-Policy, one string for both pages' <meta http-equiv> (added by the plugin
 * below) and for the header a host should send (README, "Reliability"). Scripts, workers and fonts come
 * from the site alone (no inline script, no eval, no data: font: the build inlines no font, see
 * vite.config.ts); Plotly sets inline styles, so styles allow 'unsafe-inline'; images allow data: and
 * blob: (the page icon, Plotly's image export).
 */
import type { Plugin } from 'vite';

export const CONTENT_SECURITY_POLICY = [
  "default-src 'self'",
  "script-src 'self'",
  "worker-src 'self'",
  "style-src 'self' 'unsafe-inline'",
  "img-src 'self' data: blob:",
  "font-src 'self'",
  "connect-src 'self'",
  "object-src 'none'",
  "base-uri 'self'",
  "form-action 'self'",
].join('; ');

/** The plugin: every page gets the policy as the first element of its head. */
export function contentSecurityPolicy(): Plugin {
  return {
    name: 'renh-content-security-policy',
    transformIndexHtml: () => [
      {
        tag: 'meta',
        attrs: { 'http-equiv': 'Content-Security-Policy', content: CONTENT_SECURITY_POLICY },
        injectTo: 'head-prepend',
      },
    ],
  };
}
