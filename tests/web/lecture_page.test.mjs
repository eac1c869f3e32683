// The lecture's views in the page (docs/web/lecture.md), in Chromium through puppeteer-core:
// a figure opens with its scene and sliders and a free slider renders between the panels; an
// exercise scores its start below 100 % and its solution exactly, with the C++ score.
// Runs against build/web (./scripts/build_web.sh) served by scripts/serve_web.py on 127.0.0.1,
// or against SHADELAB_WEB_URL when set (a server already running).
import assert from 'node:assert/strict';
import {spawn} from 'node:child_process';
import {existsSync} from 'node:fs';
import {createRequire} from 'node:module';
import {dirname, join} from 'node:path';
import {test} from 'node:test';
import {fileURLToPath} from 'node:url';

const repo = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
const site = join(repo, 'build', 'web');
const chromium = process.env.SHADELAB_CHROMIUM || '/usr/lib/chromium/chromium';

async function startServer() {
    if (process.env.SHADELAB_WEB_URL) return {url: process.env.SHADELAB_WEB_URL, stop() {}};
    assert.ok(existsSync(join(site, 'index.html')),
              `${site}/index.html is missing: build the site with ./scripts/build_web.sh`);
    const server = spawn('/usr/bin/python3', [join(repo, 'scripts', 'serve_web.py'), '--port', '0', '--plain', site],
                         {stdio: ['ignore', 'pipe', 'inherit']});
    const url = await new Promise((resolve, reject) => {
        let text = '';
        server.stdout.on('data', (chunk) => {
            text += chunk;
            if (text.includes('\n')) resolve(text.split('\n')[0].trim());
        });
        server.on('exit', (code) => reject(new Error(`serve_web.py exited with ${code}`)));
    });
    return {url, stop: () => server.kill('SIGTERM')};
}

test('the lecture figures and exercises work in the page', {timeout: 120000}, async () => {
    const require = createRequire(join(repo, 'apps', 'web', 'package.json'));
    const puppeteer = (await import(require.resolve('puppeteer-core'))).default;
    const server = await startServer();
    const browser = await puppeteer.launch({executablePath: chromium, args: ['--no-sandbox', '--headless=new']});
    try {
        const page = await browser.newPage();
        const errors = [];
        page.on('pageerror', (error) => errors.push(error.message));
        await page.goto(server.url);
        await page.evaluate(() => window.shadelab.ready);
        await page.waitForFunction(() => window.shadelabFigures && window.shadelabExercises, {timeout: 30000});

        // Figure 3: its scene, a slider per axis; shininess free between the panels' 10 and 27.
        await page.click('#tab-figures');
        await page.click('[data-figure="03_specular"]');
        assert.equal(await page.evaluate(() => window.shadelab.state()),
                     '#scene=gallery/03_specular.toml&specular=phong&ks=0.1&shininess=3');
        await page.waitForFunction(() => window.shadelab.lastFrame && window.shadelab.lastFrame.width === 110);
        assert.equal(await page.$$eval('#figure-axes input[type=range]', (inputs) => inputs.length), 3);
        await page.evaluate(() => {
            const slider = document.getElementById('figure-axis-2');
            slider.value = 600;
            slider.dispatchEvent(new Event('input'));
        });
        const free = Number((await page.evaluate(() => window.shadelab.state())).match(/shininess=([0-9.]+)$/)[1]);
        assert.ok(free > 27 && free < 200, `shininess ${free} between the panels' 27 and 200`);
        assert.equal((await page.evaluate(async () => (await fetch('gallery/03_specular.png')).status)), 200);
        await page.click('[data-figure="09_mach_bands"]');
        assert.match(await page.$eval('#figure-caption', (e) => e.textContent), /The PNG gallery also shows the plot/);

        // Exercise 1: the start is off, the solution exact; the reveal shows n = 27.
        await page.click('#tab-exercises');
        await page.click('[data-exercise="01_shininess"]');
        await page.waitForFunction(() => window.shadelabExercises.lastScore, {timeout: 30000});
        const start = await page.evaluate(() => window.shadelabExercises.lastScore);
        assert.equal(start.same_size, true);
        assert.ok(start.matching < 100, `the start scores ${start.matching} %`);
        await page.click('#exercise-solve');
        await page.waitForFunction(() => window.shadelabExercises.lastScore && window.shadelabExercises.lastScore.exact,
                                   {timeout: 30000});
        assert.match(await page.$eval('#exercise-score', (e) => e.textContent), /^Exact match! Score 100\.0 %/);
        assert.match(await page.$eval('#exercise-revealed', (e) => (e.hidden ? '' : e.textContent)), /shininess = 27/);
        assert.deepEqual(errors, []);
    } finally {
        await browser.close();
        server.stop();
    }
});
