// The built site's Content-Security-Policy: in force (as a header and as a <meta> tag), refusing
// inline script and eval, while the app itself (its workers and WebAssembly included) runs under it.
import { expect, test } from '@playwright/test';
import { CONTENT_SECURITY_POLICY } from '../web/src/csp';
import { choosePreset, openApp, waitForHash } from './helpers';

test.beforeEach(async ({ page }) => {
  await page.addInitScript(() => {
    const w = window as unknown as { __cspViolations: string[] };
    w.__cspViolations = [];
    document.addEventListener('securitypolicyviolation', (e) => w.__cspViolations.push(`${e.violatedDirective} ${e.blockedURI}`));
  });
});

test('the policy is sent as a header and written into the page', async ({ page }) => {
  const response = await page.goto('/');
  expect(response!.headers()['content-security-policy']).toBe(CONTENT_SECURITY_POLICY);
  await expect(page.locator('meta[http-equiv="Content-Security-Policy"]')).toHaveAttribute('content', CONTENT_SECURITY_POLICY);
  expect(CONTENT_SECURITY_POLICY).not.toMatch(/unsafe-inline|'unsafe-eval'/);
});

test('inline script and eval are refused', async ({ page }) => {
  await openApp(page);
  // Playwright's own evaluate is exempt from the page's policy, so the page is made to run the
  // code itself: an inline <script> element, and a string handed to setTimeout (an eval).
  await page.evaluate(() => {
    const s = document.createElement('script');
    s.textContent = 'window.__inlineRan = true';
    document.head.appendChild(s);
    (setTimeout as unknown as (code: string, ms: number) => number)('window.__evalRan = true', 0);
  });
  await page.waitForTimeout(200);
  const outcome = await page.evaluate(() => {
    const w = window as unknown as { __inlineRan?: boolean; __evalRan?: boolean; __cspViolations: string[] };
    return { inline: w.__inlineRan === true, evalRan: w.__evalRan === true, violations: w.__cspViolations };
  });
  expect(outcome.inline).toBe(false);
  expect(outcome.evalRan).toBe(false);
  expect(outcome.violations).toContain('script-src-elem inline');
  expect(outcome.violations).toContain('script-src eval');
});

test('the app, its workers and the wasm run under the policy without a violation', async ({ page }) => {
  await openApp(page);
  await choosePreset(page);
  await waitForHash(page);
  const violations = await page.evaluate(() => (window as unknown as { __cspViolations: string[] }).__cspViolations);
  expect(violations).toEqual([]);
});
