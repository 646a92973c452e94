// Headless-browser check of the vfleet-view page.
//   node tests/js/view_check.mjs URL EXPECTED_BOATS SCREENSHOT.png
// Opens URL (a vfleet-view on 127.0.0.1/localhost only) in Debian's Chromium
// through puppeteer-core and checks that the page loads only from its own
// origin without JS errors, shows EXPECTED_BOATS boats matching /api/fleet,
// animates them at the stream rate, draws the selected boat's field, and
// writes a 1280x800 screenshot. Prints PASS/FAIL lines; exits 1 on any
// failure, and within 60 s whatever happens.
import puppeteer from 'puppeteer-core';

const HARD_LIMIT_MS = 60000;
const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';

const [urlArg, expectedArg, shotArg] = process.argv.slice(2);
if (!urlArg || !expectedArg || !shotArg) {
  console.log('FAIL usage: node view_check.mjs URL EXPECTED_BOATS SCREENSHOT.png');
  process.exit(1);
}
let pageUrl;
try { pageUrl = new URL(urlArg); } catch (e) { console.log(`FAIL bad URL ${urlArg}`); process.exit(1); }
if (!['127.0.0.1', 'localhost', '[::1]'].includes(pageUrl.hostname) || !['http:', 'https:'].includes(pageUrl.protocol)) {
  console.log(`FAIL refusing ${urlArg}: only http(s) on 127.0.0.1/localhost is allowed`);
  process.exit(1);
}
const expected = Number.parseInt(expectedArg, 10);
if (!(expected > 0)) { console.log(`FAIL bad EXPECTED_BOATS ${expectedArg}`); process.exit(1); }

let failures = 0;
const pass = (m) => console.log(`PASS ${m}`);
const fail = (m) => { failures++; console.log(`FAIL ${m}`); };
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

let browser = null;
const hardTimer = setTimeout(() => {
  console.log(`FAIL the check did not finish within ${HARD_LIMIT_MS / 1000} s`);
  try { browser && browser.process() && browser.process().kill('SIGKILL'); } catch (_) { /* already gone */ }
  process.exit(1);
}, HARD_LIMIT_MS);
hardTimer.unref();

async function waitFor(page, fn, arg, timeoutMs, stepMs = 200) {
  const end = Date.now() + timeoutMs;
  let last;
  for (;;) {
    try { last = await page.evaluate(fn, arg); } catch (e) { last = undefined; }
    if (last && last.ok) return last;
    if (Date.now() > end) return last || { ok: false };
    await sleep(stepMs);
  }
}

async function main() {
  const origin = pageUrl.origin;
  browser = await puppeteer.launch({
    executablePath: CHROMIUM,
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--no-proxy-server', '--disable-background-networking',
      '--disable-component-update', '--disable-sync', '--metrics-recording-only', '--no-first-run'],
    defaultViewport: { width: 1280, height: 800, deviceScaleFactor: 1 },
  });
  const page = await browser.newPage();
  const foreign = [];
  const jsErrors = [];
  let requests = 0;
  page.on('request', (req) => {
    requests++;
    const u = req.url();
    let ok = false;
    try { ok = new URL(u).origin === origin; } catch (_) { ok = false; }
    if (!ok && !u.startsWith('data:') && !u.startsWith('blob:')) foreign.push(u);
  });
  page.on('pageerror', (err) => jsErrors.push(`pageerror: ${err && err.message ? err.message : err}`));
  page.on('console', (msg) => { if (msg.type() === 'error') jsErrors.push(`console.error: ${msg.text()}`); });
  page.on('requestfailed', (req) => {
    // the SSE stream is aborted when the page closes; anything else is an error
    if (!req.url().includes('/api/stream')) jsErrors.push(`request failed: ${req.url()} ${req.failure() && req.failure().errorText}`);
  });

  const resp = await page.goto(pageUrl.href, { waitUntil: 'domcontentloaded', timeout: 15000 });
  if (!resp || !resp.ok()) fail(`page load: HTTP ${resp ? resp.status() : 'none'}`);
  else pass(`page loaded: HTTP ${resp.status()}`);

  // 2. the boats
  const fleetResp = await fetch(new URL('/api/fleet', origin), { signal: AbortSignal.timeout(5000) });
  const fleet = await fleetResp.json();
  const apiIds = (fleet.boats || []).map((b) => String(b.id)).sort();
  const got = await waitFor(page, (n) => {
    const v = window.vfleetView;
    if (!v || typeof v.boats !== 'function') return { ok: false, why: 'no window.vfleetView' };
    const b = v.boats();
    return { ok: b.length === n, boats: b };
  }, expected, 20000);
  const seen = (got.boats || []).map((b) => String(b.id));
  const distinct = new Set(seen);
  if (!got.ok) fail(`page shows ${seen.length} boats, expected ${expected}${got.why ? ' (' + got.why + ')' : ''}`);
  else if (distinct.size !== seen.length) fail(`boat ids are not distinct: ${seen.join(',')}`);
  else if (JSON.stringify([...distinct].sort()) !== JSON.stringify(apiIds)) fail(`page boats ${[...distinct].sort().join(',')} != /api/fleet boats ${apiIds.join(',')}`);
  else pass(`${expected} boats shown, matching /api/fleet: ${[...distinct].sort().join(' ')}`);

  // 3. the boats move, at the stream rate
  const s0 = await page.evaluate(() => ({ frames: window.vfleetView.frames, boats: window.vfleetView.boats(), t: performance.now() }));
  await sleep(2000);
  const s1 = await page.evaluate(() => ({ frames: window.vfleetView.frames, boats: window.vfleetView.boats(), t: performance.now() }));
  const dt = (s1.t - s0.t) / 1000;
  const rate = (s1.frames - s0.frames) / dt;
  console.log(`rate: ${rate.toFixed(1)} fleet updates rendered per second (${s1.frames - s0.frames} in ${dt.toFixed(2)} s)`);
  if (rate >= 5) pass(`update rate ${rate.toFixed(1)}/s >= 5/s`);
  else fail(`update rate ${rate.toFixed(1)}/s < 5/s`);
  const before = new Map(s0.boats.map((b) => [b.id, b]));
  const still = [];
  const moves = [];
  for (const b of s1.boats) {
    const a = before.get(b.id);
    const d = a ? Math.hypot(b.x_m - a.x_m, b.y_m - a.y_m) : NaN;
    moves.push(`${b.id}:${Number.isFinite(d) ? d.toFixed(2) : '?'}m`);
    if (!(d > 0.05)) still.push(b.id);
  }
  if (!s1.boats.length) fail('no boats to watch move');
  else if (still.length) fail(`boats did not move in ${dt.toFixed(1)} s: ${still.join(',')}`);
  else pass(`every boat moved in ${dt.toFixed(1)} s: ${moves.join(' ')}`);

  // 4. the field of the first boat
  const first = seen.length ? seen[0] : apiIds[0]; // the first boat as the page lists it (the /api/fleet order)
  if (!first) fail('no boat to select');
  else {
    await page.evaluate((id) => window.vfleetView.select(id), first);
    const fr = await waitFor(page, (id) => ({ ok: window.vfleetView.selected === id && window.vfleetView.fieldSamples > 0, n: window.vfleetView.fieldSamples, sel: window.vfleetView.selected }), first, 5000);
    if (fr.ok) pass(`selected ${first}: ${fr.n} field arrows drawn`);
    else fail(`selected ${first}: no field arrows within 5 s (selected=${fr.sel}, fieldSamples=${fr.n})`);
    await sleep(600); // let the quiver and the panel settle for the picture
  }

  // 5. screenshot
  await page.screenshot({ path: shotArg, type: 'png' });
  pass(`screenshot written to ${shotArg} (1280x800)`);

  // 1. origin and errors (checked last, over the whole run)
  if (foreign.length) fail(`${foreign.length} request(s) outside ${origin}: ${[...new Set(foreign)].slice(0, 5).join(' ')}`);
  else pass(`all ${requests} requests went to ${origin}`);
  if (jsErrors.length) fail(`${jsErrors.length} JS error(s): ${jsErrors.slice(0, 5).join(' | ')}`);
  else pass('no JS errors');

  console.log(`boats seen: ${seen.join(' ')}`);
}

try {
  await main();
} catch (e) {
  fail(`check aborted: ${e && e.stack ? e.stack : e}`);
} finally {
  try { if (browser) await Promise.race([browser.close(), sleep(5000)]); } catch (_) { /* ignore */ }
  try { browser && browser.process() && browser.process().kill('SIGKILL'); } catch (_) { /* gone */ }
}
console.log(failures ? `view check: ${failures} failure(s)` : 'view check: all passed');
process.exit(failures ? 1 : 0);
