#!/usr/bin/env node
// The web page's test (issue 22, item 3): opens the page that `scree-export --web DIR` writes in
// headless Chromium (Debian's /usr/bin/chromium, WebGL 2 on SwiftShader), fails on any console
// error, page error or failed request, reads the masks view back and compares it with
// `scree-render --view masks` of the same level, camera and size.
//
//   node tests/web/page_test.mjs (--url http://127.0.0.1:PORT/index.html | --serve DIR)
//        [--camera main] [--width W --height H] --expect scree_masks.png [--min-agree 0.97]
//        [--masks-out page_masks.png] [--shaded-out shaded.png] [--screenshot shot.png]
//        [--timeout 60] [--chromium /usr/bin/chromium]
//
// A pixel agrees when its R (Mask) and G (NormalMask) each differ by at most 0.1 * 255 from the
// expected PNG's (--width and --height default to its size). Prints "agreement A (N of M
// pixels ...)"; exit 0 when A >= --min-agree, 1 on any failure (one line: the reason), 2 on bad
// arguments. --serve starts and stops its own
// `python3 -m http.server` on a free port. playwright-core comes from tools/web/node_modules
// (npm install in tools/web), or SCREE_WEB_NODE_MODULES.
import { createRequire } from 'node:module';
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import net from 'node:net';
import path from 'node:path';
import zlib from 'node:zlib';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));

// [SECTION] Arguments
const args = { camera: 'main', minAgree: 0.97, timeout: 60, chromium: '/usr/bin/chromium' };
const NAMES = { '--url': 'url', '--serve': 'serve', '--camera': 'camera', '--width': 'width', '--height': 'height',
                '--masks-out': 'masksOut', '--expect': 'expect', '--min-agree': 'minAgree', '--screenshot': 'screenshot',
                '--shaded-out': 'shadedOut', '--timeout': 'timeout', '--chromium': 'chromium' };
function usage(msg) {
    console.error(`page_test: ${msg}\nusage: node page_test.mjs (--url URL | --serve DIR) [--camera NAME] [--width W] [--height H] ` +
                  '[--expect PNG] [--min-agree F] [--masks-out PNG] [--shaded-out PNG] [--screenshot PNG] [--timeout S] [--chromium PATH]');
    process.exit(2);
}
for (let i = 2; i < process.argv.length; i += 2) {
    const k = NAMES[process.argv[i]];
    if (!k) usage(`unknown argument ${process.argv[i]}`);
    if (i + 1 >= process.argv.length) usage(`${process.argv[i]} needs a value`);
    args[k] = process.argv[i + 1];
}
// --width and --height default to the expected picture's size, else 320x180.
let expected = null;
if (args.expect) {
    try {
        expected = decodePng(args.expect);
    } catch (e) {
        usage(`--expect: ${e.message}`);
    }
}
args.width ??= expected ? expected.width : 320;
args.height ??= expected ? expected.height : 180;
for (const k of ['width', 'height', 'minAgree', 'timeout']) {
    args[k] = Number(args[k]);
    if (!Number.isFinite(args[k]) || args[k] <= 0) usage(`--${k}: not a positive number`);
}
if (!args.url === !args.serve) usage('give one of --url and --serve');

// [SECTION] PNG: non-interlaced 8-bit grey, grey+alpha, RGB or RGBA (decode), RGB (encode).
const CRC_TABLE = new Int32Array(256).map((_, n) => {
    let c = n;
    for (let k = 0; k < 8; ++k) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
    return c;
});
function crc32(buf) {
    let c = -1;
    for (const b of buf) c = CRC_TABLE[(c ^ b) & 255] ^ (c >>> 8);
    return (c ^ -1) >>> 0;
}
function decodePng(file) {
    const buf = fs.readFileSync(file);
    if (buf.readUInt32BE(0) !== 0x89504e47) throw new Error(`${file}: not a PNG`);
    let off = 8, width = 0, height = 0, channels = 0;
    const idat = [];
    while (off < buf.length) {
        const len = buf.readUInt32BE(off), type = buf.toString('latin1', off + 4, off + 8);
        const body = buf.subarray(off + 8, off + 8 + len);
        if (type === 'IHDR') {
            width = body.readUInt32BE(0);
            height = body.readUInt32BE(4);
            const depth = body[8], colour = body[9], interlace = body[12];
            channels = { 0: 1, 4: 2, 2: 3, 6: 4 }[colour];
            if (depth !== 8 || !channels || interlace !== 0)
                throw new Error(`${file}: only non-interlaced 8-bit grey/RGB/RGBA PNGs (depth ${depth}, colour type ${colour}, interlace ${interlace})`);
        } else if (type === 'IDAT') idat.push(body);
        else if (type === 'IEND') break;
        off += 12 + len;
    }
    const raw = zlib.inflateSync(Buffer.concat(idat));
    const stride = width * channels, out = new Uint8Array(width * height * 4);
    let prev = new Uint8Array(stride), cur = new Uint8Array(stride);
    for (let y = 0; y < height; ++y) {
        const filter = raw[y * (stride + 1)];
        const line = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
        for (let i = 0; i < stride; ++i) {
            const a = i >= channels ? cur[i - channels] : 0, b = prev[i], c = i >= channels ? prev[i - channels] : 0;
            let p;
            switch (filter) {
                case 0: p = 0; break;
                case 1: p = a; break;
                case 2: p = b; break;
                case 3: p = (a + b) >> 1; break;
                case 4: { const q = a + b - c, pa = Math.abs(q - a), pb = Math.abs(q - b), pc = Math.abs(q - c);
                          p = pa <= pb && pa <= pc ? a : pb <= pc ? b : c; break; }
                default: throw new Error(`${file}: bad PNG filter ${filter}`);
            }
            cur[i] = (line[i] + p) & 255;
        }
        for (let x = 0; x < width; ++x) {
            const s = x * channels, d = (y * width + x) * 4;
            const grey = channels <= 2;
            out[d] = cur[s];
            out[d + 1] = grey ? cur[s] : cur[s + 1];
            out[d + 2] = grey ? cur[s] : cur[s + 2];
            out[d + 3] = channels === 2 ? cur[s + 1] : channels === 4 ? cur[s + 3] : 255;
        }
        [prev, cur] = [cur, prev];
    }
    return { width, height, data: out };
}
function encodePng(file, { width, height, data }) {  // data: RGBA, top row first; written as RGB
    const raw = Buffer.alloc((width * 3 + 1) * height);
    for (let y = 0; y < height; ++y)
        for (let x = 0; x < width; ++x)
            for (let c = 0; c < 3; ++c) raw[y * (width * 3 + 1) + 1 + x * 3 + c] = data[(y * width + x) * 4 + c];
    const chunk = (type, body) => {
        const head = Buffer.alloc(8);
        head.writeUInt32BE(body.length, 0);
        head.write(type, 4, 'latin1');
        const crc = Buffer.alloc(4);
        crc.writeUInt32BE(crc32(Buffer.concat([head.subarray(4), body])), 0);
        return Buffer.concat([head, body, crc]);
    };
    const ihdr = Buffer.alloc(13);
    ihdr.writeUInt32BE(width, 0);
    ihdr.writeUInt32BE(height, 4);
    ihdr[8] = 8; ihdr[9] = 2;  // 8-bit RGB
    fs.mkdirSync(path.dirname(path.resolve(file)), { recursive: true });
    fs.writeFileSync(file, Buffer.concat([Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]), chunk('IHDR', ihdr),
                                          chunk('IDAT', zlib.deflateSync(raw)), chunk('IEND', Buffer.alloc(0))]));
}

// [SECTION] The run
let server = null, browser = null;
async function cleanup() {
    if (browser) await browser.close().catch(() => {});
    browser = null;
    if (server && server.exitCode === null) server.kill('SIGTERM');
    server = null;
}
async function finish(code, line) {
    (code === 0 ? console.log : console.error)(line);
    await cleanup();
    process.exit(code);
}
process.on('SIGINT', () => finish(1, 'page_test: FAIL: interrupted'));

function freePort() {
    return new Promise((resolve, reject) => {
        const s = net.createServer();
        s.on('error', reject);
        s.listen(0, '127.0.0.1', () => { const { port } = s.address(); s.close(() => resolve(port)); });
    });
}
async function serve(dir) {
    if (!fs.existsSync(path.join(dir, 'index.html'))) throw new Error(`${dir}: no index.html`);
    const port = await freePort();
    server = spawn('python3', ['-m', 'http.server', String(port), '--bind', '127.0.0.1', '--directory', dir],
                   { stdio: ['ignore', 'ignore', 'pipe'] });
    let stderr = '';
    server.stderr.on('data', (d) => { stderr = (stderr + d).slice(-2000); });
    const url = `http://127.0.0.1:${port}/index.html`;
    for (let i = 0; i < 100; ++i) {
        if (server.exitCode !== null) throw new Error(`python3 -m http.server exited: ${stderr.trim().split('\n').pop()}`);
        try {
            if ((await fetch(url)).ok) return url;
        } catch { /* not up yet */ }
        await new Promise((r) => setTimeout(r, 100));
    }
    throw new Error('python3 -m http.server did not answer in 10 s');
}

function loadPlaywright() {
    const from = process.env.SCREE_WEB_NODE_MODULES
        ? path.join(process.env.SCREE_WEB_NODE_MODULES, '..', 'package.json')
        : path.join(here, '..', '..', 'tools', 'web', 'package.json');
    try {
        return createRequire(from)('playwright-core');
    } catch (e) {
        throw new Error(`playwright-core not found from ${path.dirname(from)} (run npm install in tools/web): ${e.message}`);
    }
}

async function run() {
    const { chromium } = loadPlaywright();
    const base = args.url || await serve(args.serve);
    browser = await chromium.launch({
        executablePath: args.chromium,
        headless: true,
        args: ['--use-angle=swiftshader', '--use-gl=angle', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist',
               '--enable-webgl', '--no-sandbox', '--disable-dev-shm-usage'],
    });
    const problems = [];
    const open = async (query, viewport) => {
        const page = await browser.newPage({ viewport, deviceScaleFactor: 1 });
        page.on('console', (m) => { if (m.type() === 'error') problems.push(`console error: ${m.text()}${m.location()?.url ? ` (${m.location().url})` : ''}`); });
        page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
        page.on('requestfailed', (r) => problems.push(`request failed: ${r.url()} (${r.failure()?.errorText})`));
        page.on('response', (r) => { if (r.status() >= 400) problems.push(`HTTP ${r.status()}: ${r.url()}`); });
        const url = new URL(base);
        for (const [k, v] of Object.entries(query)) url.searchParams.set(k, v);
        const t0 = Date.now();
        await page.goto(url.href, { waitUntil: 'load' });
        const ok = await page.waitForFunction(() => window.screeReady === true || window.screeError !== undefined, null,
                                              { timeout: args.timeout * 1000, polling: 100 }).then(() => true, () => false);
        if (problems.length) throw new Error(problems[0]);
        if (!ok) throw new Error(`timeout: the page was not ready in ${args.timeout} s`);
        const seconds = (Date.now() - t0) / 1000;
        const t = await page.evaluate(() => window.screeTimings || {});
        console.log(`page_test: ${query.view || 'shaded'} view ready in ${seconds.toFixed(2)} s` +
                    Object.entries(t).map(([k, v]) => `, ${k} ${Number(v).toFixed(2)} s`).join(''));
        return page;
    };
    const read = async (page) => {
        const img = await page.evaluate(() => window.screeReadPixels());
        if (img.width !== args.width || img.height !== args.height)
            throw new Error(`the page rendered ${img.width}x${img.height}, not ${args.width}x${args.height}`);
        return { width: img.width, height: img.height, data: Uint8Array.from(img.data) };
    };
    const viewport = { width: args.width, height: args.height };
    const common = { camera: args.camera, width: String(args.width), height: String(args.height), ui: '0' };

    const masksPage = await open({ ...common, view: 'masks' }, viewport);
    const masks = await read(masksPage);
    await masksPage.close();
    if (args.masksOut) encodePng(args.masksOut, masks);
    if (args.shadedOut) {
        const p = await open({ ...common, view: 'shaded' }, viewport);
        encodePng(args.shadedOut, await read(p));
        await p.close();
    }
    if (args.screenshot) {
        const p = await open({ camera: args.camera }, { width: 1280, height: 720 });
        await p.screenshot({ path: args.screenshot });
        await p.close();
    }
    if (problems.length) throw new Error(problems[0]);

    if (!expected) return finish(0, 'page_test: ok (no --expect: nothing compared)');
    const want = expected;
    if (want.width !== masks.width || want.height !== masks.height)
        throw new Error(`${args.expect} is ${want.width}x${want.height}, the page ${masks.width}x${masks.height}`);
    const tol = 0.1 * 255;
    let agree = 0;
    const n = want.width * want.height;
    for (let i = 0; i < n; ++i) {
        const dr = Math.abs(want.data[i * 4] - masks.data[i * 4]), dg = Math.abs(want.data[i * 4 + 1] - masks.data[i * 4 + 1]);
        if (dr <= tol && dg <= tol) ++agree;
    }
    const a = agree / n;
    const line = `agreement ${a.toFixed(4)} (${agree} of ${n} pixels agree within 0.1 on R and G; need ${args.minAgree})`;
    if (a < args.minAgree) return finish(1, `page_test: FAIL: ${line}`);
    return finish(0, `page_test: ok: ${line}`);
}

const watchdog = setTimeout(() => finish(1, `page_test: FAIL: timeout after ${args.timeout * 3} s`), args.timeout * 3000);
watchdog.unref();
run().catch((e) => finish(1, `page_test: FAIL: ${String(e.message || e).split('\n')[0]}`));
