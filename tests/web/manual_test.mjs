// Drives an exported web manual in headless Chromium (SwiftShader WebGL) through playwright-core:
// the page loads from file:// without console errors, lists one step per step of the sequence,
// Next moves exactly the step's parts (read back through window.unboltManual) and shows its
// title, parts and guide, the arrow keys
// step, the order switch reverses the steps, the model draws once per geometry, the layout fits
// a tablet, and the first and a middle step look like their references.
//   node manual_test.mjs NODE_MODULES CHROMIUM MANUAL_DIR REFERENCE_DIR SCREENSHOT_DIR
import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const [modules, chromiumPath, manualDir, referenceDir, screenshotDir] = process.argv.slice(2);
const { chromium } = await import(pathToFileURL(path.join(modules, 'playwright-core', 'index.mjs')).href);

// As tests/views/reference_images.h a channel may differ by 24, but only 0.2% of the pixels by
// more (not 1%): two steps of the press differ in a washer, under 1% of the picture.
const kChannelTolerance = 24;
const kAllowedFraction = 0.002;
const kViewport = { width: 1280, height: 800 };

const failures = [];
function check(condition, message) {
  if (!condition) failures.push(message);
  console.log(`${condition ? 'ok  ' : 'FAIL'} ${message}`);
}

const sequence = JSON.parse(fs.readFileSync(path.join(manualDir, 'sequence.json'), 'utf8'));
fs.mkdirSync(screenshotDir, { recursive: true });

const browser = await chromium.launch({
  executablePath: chromiumPath,
  headless: true,
  args: ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist', '--disable-gpu-sandbox'],
});
const page = await browser.newPage({ viewport: kViewport, deviceScaleFactor: 1 });
const problems = [];
page.on('console', (message) => {
  if (message.type() === 'error' || message.type() === 'warning') problems.push(`${message.type()}: ${message.text()}`);
});
page.on('pageerror', (error) => problems.push(`page error: ${error.message}`));
page.on('requestfailed', (request) => problems.push(`request failed: ${request.url()}`));

await page.goto(pathToFileURL(path.join(manualDir, 'index.html')).href);
try {
  await page.waitForFunction(() => window.unboltManual && window.unboltManual.ready, null, { timeout: 30000 });
} catch (error) {
  console.log(`FAIL the page did not get ready: ${error.message}\n${problems.join('\n')}`);
  await browser.close();
  process.exit(1);
}
const hook = (body, arg) => page.evaluate(body, arg);

// Steps: one per step of the sequence (the press has no authored merges).
const count = await hook(() => window.unboltManual.stepCount());
const listed = await page.locator('#step-list li').count();
check(count === sequence.steps.length, `${count} steps, as the sequence's ${sequence.steps.length}`);
check(listed === count, `the step list shows ${listed} steps`);
check(count >= 3, 'the press has at least three steps');

const partCount = sequence.parts.length;
const states = () => hook((n) => Array.from({ length: n }, (_, p) => window.unboltManual.partState(p)), partCount);
const moved = (state) => Math.hypot(...state.offset) > 1e-6;

// At the first step (shown at its end), only its parts are away from the assembled pose.
const first = await states();
const firstParts = new Set(sequence.steps[0].parts);
check(first.every((s, p) => moved(s) === firstParts.has(p)), 'step 1 moves exactly its parts');
check(first.every((s) => s.present), 'every part is there at step 1 of the disassembly');

// Next: the second step's parts move, the first step's have gone, the rest stay.
await page.click('#next');
await page.waitForFunction(() => !window.unboltManual.animating(), null, { timeout: 10000 });
const second = await states();
const secondParts = new Set(sequence.steps[1].parts);
check(await hook(() => window.unboltManual.currentStep()) === 1, 'Next shows step 2');
check(second.every((s, p) => moved(s) === secondParts.has(p)), 'step 2 moves exactly its parts');
check([...firstParts].every((p) => !second[p].present), "step 1's parts are gone at step 2");
check((await page.textContent('#step-counter')).includes('2'), 'the counter says step 2');
const secondTitle = await hook(() => window.unboltManual.step(1).title);
check(await page.textContent('#step-title') === secondTitle, `the details show step 2's title "${secondTitle}"`);
check(await page.locator('#step-parts tr').count() > 0, "the details list step 2's parts");
check(await hook(() => window.unboltManual.guidePieces()) > 0, 'step 2 has a guide');

// Arrow keys.
await page.keyboard.press('ArrowRight');
check(await hook(() => window.unboltManual.currentStep()) === 2, 'the right arrow shows step 3');
await page.keyboard.press('ArrowLeft');
await page.keyboard.press('ArrowLeft');
check(await hook(() => window.unboltManual.currentStep()) === 0, 'the left arrow goes back to step 1');

// Instancing: the model draws once per geometry, and once more for its edges.
const meshes = await hook(() => window.unboltManual.instancedMeshes());
const calls = await hook(() => window.unboltManual.modelDrawCalls());
check(calls === 2 * meshes, `the model takes ${calls} draws, surfaces and edges once per geometry (${meshes})`);
check(meshes < partCount, `fewer geometries (${meshes}) than parts (${partCount})`);

// Reference screenshots of the 3D view: the first and a middle step of the disassembly.
async function comparedScreenshot(name, index) {
  await hook((i) => window.unboltManual.goTo(i, false), index);
  const actual = await page.locator('#viewport canvas').screenshot();
  fs.writeFileSync(path.join(screenshotDir, `${name}.png`), actual);
  const reference = path.join(referenceDir, `${name}.png`);
  if (process.env.UNBOLT_UPDATE_REFERENCES === '1') {
    fs.writeFileSync(reference, actual);
    return;
  }
  if (!fs.existsSync(reference)) {
    check(false, `no reference ${reference} (run with UNBOLT_UPDATE_REFERENCES=1)`);
    return;
  }
  const difference = await page.evaluate(async ([a, b, tolerance]) => {
    const pixels = async (base64) => {
      const image = new Image();
      image.src = `data:image/png;base64,${base64}`;
      await image.decode();
      const canvas = new OffscreenCanvas(image.width, image.height);
      const context = canvas.getContext('2d');
      context.drawImage(image, 0, 0);
      return context.getImageData(0, 0, image.width, image.height);
    };
    const [x, y] = [await pixels(a), await pixels(b)];
    if (x.width !== y.width || x.height !== y.height) return 1;
    let over = 0;
    for (let i = 0; i < x.data.length; i += 4)
      for (let c = 0; c < 3; ++c)
        if (Math.abs(x.data[i + c] - y.data[i + c]) > tolerance) { ++over; break; }
    return over / (x.width * x.height);
  }, [actual.toString('base64'), fs.readFileSync(reference).toString('base64'), kChannelTolerance]);
  check(difference <= kAllowedFraction,
        `${name} matches its reference (${(100 * difference).toFixed(2)}% of pixels differ by more than ${kChannelTolerance})`);
}
const middle = Math.floor(count / 2);
await comparedScreenshot('press-step-first', 0);
await comparedScreenshot('press-step-middle', middle);
await page.screenshot({ path: path.join(screenshotDir, 'press-page-middle.png') });

// The order switch: assembly runs the same steps backwards.
await page.click('[data-order="assembly"]');
check(await hook(() => window.unboltManual.order()) === 'assembly', 'the switch shows the assembly order');
check(await hook(() => window.unboltManual.stepCount()) === count, 'assembly has as many steps');
const assemblyFirst = await hook(() => window.unboltManual.step(0).parts);
const lastParts = sequence.steps[count - 1].parts;
check(JSON.stringify(assemblyFirst) === JSON.stringify(lastParts), "assembly starts with the disassembly's last step");
const assembled = await states();
check(lastParts.every((p) => assembled[p].present), "assembly step 1 shows the last disassembly step's parts");
check(assembled.every((s) => !moved(s)), 'assembly steps end in the assembled pose');
await page.screenshot({ path: path.join(screenshotDir, 'press-page-assembly.png') });

// A tablet held upright: nothing runs off the side.
await page.setViewportSize({ width: 768, height: 1024 });
await page.waitForTimeout(200);
const overflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
check(overflow <= 0, `the page fits a 768 px wide tablet (overflow ${overflow} px)`);
await page.screenshot({ path: path.join(screenshotDir, 'press-page-tablet.png') });

check(problems.length === 0, `no console errors or warnings${problems.length ? `: ${problems.join('; ')}` : ''}`);
await browser.close();
if (failures.length) {
  console.log(`web_manual: ${failures.length} checks failed`);
  process.exit(1);
}
console.log('web_manual: all checks passed');
