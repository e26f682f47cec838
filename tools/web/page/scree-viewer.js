// The level as a web page: loads level.glb (the layout that scree-export writes; its layout is in
// docs, "scree-export: what the .glb holds") and draws it with the deposit shader, live, in WebGL 2.
//
// One deposit law for both renderers: the fragment shader here is a small WebGL preamble
// (uniforms, the page's own fetchDeposit()), then deposit_law.glsl fetched at run time — the very
// file that scree-render's shaders/deposit.frag includes — then a main() that calls the law the
// way deposit.frag does (depositSurface, depositMasks, depositUvMapped / depositTriplanar,
// depositShade). No formula of the law is written here.
//
// Rocks: one THREE.InstancedMesh per instanced node (one node per scatter cell) and LOD, built here
// from the node's EXT_mesh_gpu_instancing accessors (not by GLTFLoader's own InstancedMesh): the
// LOD meshes share the asset's vertex buffers and the node's instance buffers (TRS as matrices,
// _COVERAGE, _DEPOSIT_DIRECTION, _PRESET and every parameter that varies within the node, read as
// flat varyings); a parameter the same for the whole node comes from its extras.scree.deposit as a
// uniform (the shader is generated per node: P_<param> is a varying or a uniform). LODs follow
// scree-render's rules: a rock takes the coarsest LOD whose geometric error (the asset's
// lod_errors) projects within rock_error_pixels, a terrain chunk a LOD by its projected size, with
// the renderer's chunk patches. three culls nodes by their bounds.
// Frames are drawn as scree-render's: linear into a multisampled half-float target, then exposure,
// ACES (shaded view only) and sRGB encoding in one present pass; textures carry a mip chain built
// here as the CI's Mesa llvmpipe builds its own (see MIP_LLVMPIPE).
//
// What the page leaves out or does differently from scree-render:
//   - no sun shadows (sunVisibility = 1) and no shelter maps (exposed = 1): deposit reaches under
//     overhangs and beside rocks where scree-render's shelter maps keep it off;
//   - the unmerged textures (scree-render's default is the merged four-texture packing: the same
//     texels; its grey-deposit packedColor is not used);
//   - rocks are split by LOD per node when a node straddles a threshold (the same LOD per rock
//     as scree-render), no PIXEL_PARAMS (the same values either way);
//   - MSAA is the browser's 4 samples;
//   - choosing a preset for a layer gives its nodes that preset's textures, mapping and every
//     parameter, keeping the per-rock variation of coverage (as a shift), texture offset and
//     rotation only; the terrain counts as a layer, "terrain";
//   - the debug views' background is black, as scree-render's debug views are (not sky.background).
// URL query: view=shaded|masks|normals|geometric-normals, camera=NAME, width=W&height=H (exact CSS
// pixels, pixel ratio 1), ui=0 (no panel). Tests read window.screeReady (true after the first full
// frame) and window.screeReadPixels() ({width, height, data: RGBA bytes, top row first}).
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

// [SECTION] Errors: every one on the page and in the console.
const errorBox = document.getElementById('error');
function fail(e) {
    const msg = e instanceof Error ? e.message : String(e && e.message ? e.message : e);
    console.error('scree-viewer: ' + msg);
    errorBox.hidden = false;
    errorBox.textContent += (errorBox.textContent ? '\n' : '') + msg;
    window.screeError = msg;
}
window.addEventListener('error', (ev) => fail(ev.error || ev.message));
window.addEventListener('unhandledrejection', (ev) => fail(ev.reason));

// [SECTION] The deposit parameters (extras keys; attribute `_` + upper case, direction:
// _DEPOSIT_DIRECTION) and their component counts.
const PARAMS = {
    coverage: 1, transition: 1, thickness: 1, shadow_width: 1, shadow_color: 3, direction: 3, profile: 1,
    specular_strength: 1, specular_deposit_strength: 1, glossiness: 1, glossiness_deposit: 1, deposit_tiling: 1,
    normal_deposit_strength: 1, detail_tiling: 1, rim_light: 3, rim_light_deposit: 3, rim_power: 1,
    deposit_color: 3, crevice: 1, shelter: 1, texture_offset: 2, texture_rotation: 1, line: 1, line_band: 1,
};
const attributeOf = (name) => (name === 'direction' ? '_DEPOSIT_DIRECTION' : '_' + name.toUpperCase());
const glslType = (n) => ['float', 'vec2', 'vec3', 'vec4'][n - 1];
// Kept per rock when a layer's preset is replaced from the panel.
const KEPT_ON_PRESET_CHANGE = new Set(['coverage', 'texture_offset', 'texture_rotation']);
const TEXTURE_KEYS = ['diffuse', 'specular', 'normal', 'cavity', 'detail_diffuse', 'detail_normal'];
const MAX_PRESET_SLOTS = 5;  // 6 surface maps + 2 per preset within WebGL 2's 16 texture units

// The views, numbered as scree-render's (--view): the debug ones are written without exposure or tone curve.
const VIEWS = ['shaded', 'masks', 'normals', 'geometric-normals'];
const query = new URLSearchParams(location.search);
const options = {
    view: Math.max(0, VIEWS.indexOf(query.get('view') || 'shaded')),
    camera: query.get('camera'),
    width: parseInt(query.get('width') || '0', 10),
    height: parseInt(query.get('height') || '0', 10),
    ui: query.get('ui') !== '0',
};
const fixedSize = options.width > 0 && options.height > 0;

// Uniforms every deposit material shares (the panel edits them in place).
const shared = {
    uView: { value: options.view },
    uSunDirection: { value: new THREE.Vector3(0, 1, 0) },
    uSunColor: { value: new THREE.Vector3() },
    uSkyColor: { value: new THREE.Vector3() },
    uGroundColor: { value: new THREE.Vector3() },
    uExposure: { value: 1 },
    uTonemap: { value: 0 },
    uCoverageOffset: { value: 0 },
    uDirectionOverride: { value: new THREE.Vector4(0, 1, 0, 0) },  // w > 0.5: xyz replaces every direction
};

// [SECTION] Shaders
const VERTEX_MAIN = /* glsl */ `
void main() {
    mat4 model = modelMatrix;
#ifdef USE_INSTANCING
    model = modelMatrix * instanceMatrix;
#endif
    vec4 world = model * vec4(position, 1.0);
    mat3 m3 = mat3(model);
    vWorldPos = world.xyz;
    // The normal matrix, the inverse-transpose of the model's 3x3: for T*R*S (no shear) that is its
    // columns divided by their squared lengths.
    vNormal = mat3(m3[0] / dot(m3[0], m3[0]), m3[1] / dot(m3[1], m3[1]), m3[2] / dot(m3[2], m3[2])) * normal;
    vTangent = vec4(m3 * tangent.xyz, tangent.w);
    writeParams();
    vUv = uv;
    vDetailUv = uv * PV_detail_tiling;
    float r = radians(PV_texture_rotation);
    vec2 cs = PV_deposit_tiling * vec2(cos(r), sin(r));
    vDepositUv = vec2(cs.x * uv.x - cs.y * uv.y, cs.y * uv.x + cs.x * uv.y) + PV_texture_offset;
    gl_Position = projectionMatrix * viewMatrix * world;
}
`;

// Mirrors shaders/deposit.frag's main() (tangentFrame and unpackNormal are the law's).
const FRAGMENT_MAIN = /* glsl */ `
void main() {
    mat3 TBN = tangentFrame(vNormal, vTangent);
    vec3 baseColor = texture(tDiffuse, vUv).rgb;
    float specularMap = texture(tSpecular, vUv).r;
    vec3 nMap = unpackNormal(texture(tNormal, vUv).rgb);
    float cavityMap = texture(tCavity, vUv).r;
    vec3 nDetail = unpackNormal(texture(tDetailNormal, vDetailUv).rgb);
    float detailMap = texture(tDetailDiffuse, vDetailUv).r;
    DepositSurface s = depositSurface(TBN, baseColor, specularMap, nMap, cavityMap, nDetail, detailMap);

    DepositMaskParams mp;
    mp.coverage = P_coverage + uCoverageOffset;
    mp.transition = P_transition;
    mp.thickness = P_thickness;
    mp.shadowWidth = P_shadow_width;
    mp.crevice = P_crevice;
    mp.profile = P_profile;
    mp.line = P_line;
    mp.lineBand = P_line_band;
    mp.direction = uDirectionOverride.w > 0.5 ? normalize(uDirectionOverride.xyz) : normalize(P_direction);
    float exposed = 1.0;  // no shelter maps on the page
    DepositMasks m = depositMasks(s, vWorldPos.y, exposed, mp, true);

    float r = radians(P_texture_rotation);
    vec2 cs = vec2(cos(r), sin(r));
    vec4 xform = vec4(P_deposit_tiling * cs, cs);
    DepositTexel dep;
#if MAPPING == 0
    dep = depositUvMapped(TBN, vDepositUv, vLayer, xform.zw);
#elif MAPPING == 1
    dep = depositTriplanar(TBN[2], vWorldPos, xform, P_texture_offset, vLayer);
#else
    if (mappingOf(vLayer) > 0.5) dep = depositTriplanar(TBN[2], vWorldPos, xform, P_texture_offset, vLayer);
    else dep = depositUvMapped(TBN, vDepositUv, vLayer, xform.zw);
#endif

    vec3 color;
    if (uView == 1) {
        color = vec3(m.mask, m.normalMask, m.shadowMask);
    } else if (uView == 2) {
        color = s.nBase * 0.5 + 0.5;
    } else if (uView == 3) {
        color = normalize(vNormal) * 0.5 + 0.5;
    } else {
        DepositShadeParams sp;
        sp.shadowColor = P_shadow_color;
        sp.specularStrength = P_specular_strength;
        sp.specularDepositStrength = P_specular_deposit_strength;
        sp.glossiness = P_glossiness;
        sp.glossinessDeposit = P_glossiness_deposit;
        sp.rimPower = P_rim_power;
        sp.rimLight = P_rim_light;
        sp.rimLightDeposit = P_rim_light_deposit;
        DepositLights l = DepositLights(normalize(uSunDirection), uSunColor, uSkyColor, uGroundColor);
        vec3 V = normalize(cameraPosition - vWorldPos);
        color = depositShade(s, m, dep, sp, l, V, 1.0);  // no sun shadows on the page
    }
    outColor = vec4(color, 1.0);  // linear, into the multisampled float target (the present pass encodes)
}
`;

let depositLawSource = '';
const programs = new Map();  // shader text by key
const materials = new Map(); // material by spec key

// spec: { instanced, attrs: [param names read per rock], values: {param: value}, presets: [preset
// indices bound, slot order], layerAttr: whether _PRESET is read, layerConst, shift: coverage shift
// per level preset or null, textures: {key: Texture}, deposit: [{diffuse, normal, mapping}] }
function depositMaterial(spec) {
    const key = JSON.stringify([spec.instanced, spec.attrs, spec.values, spec.presets, spec.layerAttr, spec.layerConst,
                                spec.shift, spec.textureIds]);
    if (materials.has(key)) return materials.get(key);
    const uniforms = { ...shared };
    const vs = ['#ifndef USE_TANGENT', 'in vec4 tangent;', '#endif'];
    const fs = ['layout(location = 0) out vec4 outColor;'];
    const common = [];
    const writes = [];
    for (const [name, n] of Object.entries(PARAMS)) {
        const t = glslType(n);
        if (spec.attrs.includes(name)) {
            vs.push(`in ${t} a_${name};`, `flat out ${t} v_${name};`, `#define PV_${name} a_${name}`);
            fs.push(`flat in ${t} v_${name};`, `#define P_${name} v_${name}`);
            if (name === 'coverage' && spec.shift) writes.push(`v_coverage = a_coverage + uCoverageShift[min(int(a_preset + 0.5), ${spec.shift.length - 1})];`);
            else writes.push(`v_${name} = a_${name};`);
        } else {
            const v = spec.values[name];
            if (v === undefined) throw new Error(`deposit parameter "${name}" is neither an attribute nor in extras`);
            common.push(`uniform ${t} u_${name};`);
            vs.push(`#define PV_${name} u_${name}`);
            fs.push(`#define P_${name} u_${name}`);
            uniforms['u_' + name] = { value: n === 1 ? Number(v) : new THREE[`Vector${n}`]().fromArray(v) };
        }
    }
    if (spec.layerAttr) vs.push('in float a_preset;');
    if (spec.shift) {
        common.push(`uniform float uCoverageShift[${spec.shift.length}];`);
        uniforms.uCoverageShift = { value: spec.shift };
    }
    vs.push('flat out float vLayer;');
    fs.push('flat in float vLayer;');
    writes.push(spec.layerAttr && spec.layerConst < 0 ? 'vLayer = a_preset;' : `vLayer = ${spec.layerConst.toFixed(1)};`);
    const varyings = ['vec3 vWorldPos', 'vec3 vNormal', 'vec4 vTangent', 'vec2 vUv', 'vec2 vDetailUv', 'vec2 vDepositUv'];
    vs.push(...varyings.map((v) => `out ${v};`));
    fs.push(...varyings.map((v) => `in ${v};`));
    common.push('uniform int uView;', 'uniform vec3 uSunDirection, uSunColor, uSkyColor, uGroundColor;',
                'uniform float uCoverageOffset;',
                'uniform vec4 uDirectionOverride;');
    vs.push(...common, `void writeParams() {\n    ${writes.join('\n    ')}\n}`, VERTEX_MAIN);

    // The surface maps, then each bound preset's two deposit textures; fetchDeposit picks by layer.
    const samplers = { tDiffuse: 'diffuse', tSpecular: 'specular', tNormal: 'normal', tCavity: 'cavity',
                       tDetailDiffuse: 'detail_diffuse', tDetailNormal: 'detail_normal' };
    for (const [u, k] of Object.entries(samplers)) {
        fs.push(`uniform sampler2D ${u};`);
        uniforms[u] = { value: spec.textures[k] };
    }
    const slots = spec.presets.slice(0, MAX_PRESET_SLOTS);
    slots.forEach((p, i) => {
        fs.push(`uniform sampler2D tDepositDiffuse${i}, tDepositNormal${i};`);
        uniforms['tDepositDiffuse' + i] = { value: spec.deposit[p].diffuse };
        uniforms['tDepositNormal' + i] = { value: spec.deposit[p].normal };
    });
    const mappings = slots.map((p) => spec.deposit[p].mapping);
    const mapping = mappings.every((m) => m === 0) ? 0 : mappings.every((m) => m === 1) ? 1 : 2;
    fs.push(...common, `#define MAPPING ${mapping}`);

    const pick = (body) => slots.length === 1 ? body(0)
        : slots.map((p, i) => (i + 1 < slots.length ? `if (abs(layer - ${p.toFixed(1)}) < 0.5) ` : '') + `{ ${body(i)} }`).join(' else ');
    const fetch = `
DepositTexel fetchDeposit(vec2 st, float layer) {
    vec4 c;
    vec3 n;
    ${pick((i) => `c = texture(tDepositDiffuse${i}, st); n = texture(tDepositNormal${i}, st).rgb;`)}
    DepositTexel d;
    d.color = c.rgb * P_deposit_color;
    d.specular = c.a;
    d.normal = unpackNormal(n);
    d.normal.xy *= P_normal_deposit_strength;
    return d;
}
float mappingOf(float layer) {
    ${slots.length === 1 ? `return ${mappings[0].toFixed(1)};`
        : slots.map((p, i) => `if (abs(layer - ${p.toFixed(1)}) < 0.5) return ${mappings[i].toFixed(1)};`).join('\n    ') + '\n    return 0.0;'}
}
`;
    const fragmentShader = [fs.join('\n'), '#define SCREE_DEPOSIT_MAPPING  // this shader maps the deposit: it defines fetchDeposit()',
                            '// ---- deposit_law.glsl ----', depositLawSource, '// ---- the page ----', fetch,
                            FRAGMENT_MAIN].join('\n');
    const material = new THREE.ShaderMaterial({
        name: 'scree deposit',
        glslVersion: THREE.GLSL3,
        vertexShader: vs.join('\n'),
        fragmentShader,
        uniforms,
    });
    materials.set(key, material);
    return material;
}

// [SECTION] Loading
// Textures get their mip chains from here, not from the browser's generateMipmap(): scree-render's
// come from its GL driver, and Mesa llvmpipe's (the CI's) rounds up: each level is two passes of
// (a + b + 1) >> 1, horizontal then vertical (exact for linear 8-bit maps), +0.5/255 per level on
// average, so that a distant normal map there leans about +0.02 in tangent x and y. MIP_LLVMPIPE
// = true builds that chain (sRGB maps too, on their encoded values: 88 % of llvmpipe's texels
// exactly, the rest within about 1/255); false the exact box filter, round to nearest, sRGB maps
// averaged in linear light (right for a renderer whose driver filters exactly).
const MIP_LLVMPIPE = true;
let decoder = null;  // a small WebGL 2 context that reads an image's exact bytes back
function imageBytes(image) {
    if (!decoder) {
        const gl = new OffscreenCanvas(1, 1).getContext('webgl2');
        if (!gl) throw new Error('WebGL 2 is not available (texture decoding)');
        decoder = { gl, tex: gl.createTexture(), fbo: gl.createFramebuffer() };
    }
    const { gl, tex, fbo } = decoder;
    const w = image.width, h = image.height;
    gl.bindTexture(gl.TEXTURE_2D, tex);
    gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, false);
    gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, false);
    gl.pixelStorei(gl.UNPACK_COLORSPACE_CONVERSION_WEBGL, gl.NONE);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, w, h, 0, gl.RGBA, gl.UNSIGNED_BYTE, image);
    gl.bindFramebuffer(gl.FRAMEBUFFER, fbo);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex, 0);
    const data = new Uint8Array(w * h * 4);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, data);  // row 0: the image's top row, as uploaded
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, 1, 1, 0, gl.RGBA, gl.UNSIGNED_BYTE, null);
    return { data, width: w, height: h };
}
const SRGB_TO_LINEAR = Float64Array.from({ length: 256 }, (_, i) => {
    const v = i / 255;
    return v <= 0.04045 ? v / 12.92 : Math.pow((v + 0.055) / 1.055, 2.4);
});
function mipChain(level0, srgb) {
    const encode = (v) => (v <= 0.0031308 ? 12.92 * v : 1.055 * Math.pow(v, 1 / 2.4) - 0.055) * 255;
    const box = MIP_LLVMPIPE ? (p, q, r, s) => (((p + q + 1) >> 1) + ((r + s + 1) >> 1) + 1) >> 1
                             : (p, q, r, s) => (p + q + r + s + 2) >> 2;
    const boxSrgb = MIP_LLVMPIPE ? box : (p, q, r, s) => Math.min(255, Math.round(encode(
        (SRGB_TO_LINEAR[p] + SRGB_TO_LINEAR[q] + SRGB_TO_LINEAR[r] + SRGB_TO_LINEAR[s]) / 4)));
    const levels = [level0];
    for (let src = level0; src.width > 1 || src.height > 1;) {
        const w = Math.max(1, src.width >> 1), h = Math.max(1, src.height >> 1);
        const out = new Uint8Array(w * h * 4), d = src.data, sw = src.width;
        const dx = src.width > 1 ? 4 : 0, dy = src.height > 1 ? 4 * sw : 0;
        for (let y = 0; y < h; ++y)
            for (let x = 0; x < w; ++x) {
                const i = (2 * y * sw + 2 * x) * 4, o = (y * w + x) * 4;
                for (let c = 0; c < 4; ++c) {
                    const f = srgb && c < 3 ? boxSrgb : box, k = i + c;
                    out[o + c] = f(d[k], d[k + dx], d[k + dy], d[k + dx + dy]);
                }
            }
        src = { data: out, width: w, height: h };
        levels.push(src);
    }
    return levels;
}
// A texture of the export; with `alphaIndex`, that texture's red channel goes into alpha (a
// preset's DiffuseDeposit and SpecularDeposit, two files in the export, one RGBA texture here as in
// the renderer: 2 texture units a preset).
function texture(parser, cache, index, srgb, alphaIndex) {
    const key = `${index}${srgb ? 's' : 'l'}${alphaIndex === undefined ? '' : '+' + alphaIndex}`;
    if (!cache.has(key)) {
        const alpha = alphaIndex === undefined ? Promise.resolve(null) : parser.getDependency('texture', alphaIndex);
        cache.set(key, Promise.all([parser.getDependency('texture', index), alpha]).then(([t, a]) => {
            const level0 = imageBytes(t.image);
            if (a) {
                const s = imageBytes(a.image);
                if (s.width !== level0.width || s.height !== level0.height)
                    throw new Error(`textures ${index} and ${alphaIndex}: a preset's diffuse and specular differ in size`);
                for (let i = 3; i < level0.data.length; i += 4) level0.data[i] = s.data[i - 3];
            }
            const levels = mipChain(level0, srgb);
            const c = new THREE.DataTexture(levels[0].data, levels[0].width, levels[0].height, THREE.RGBAFormat, THREE.UnsignedByteType);
            c.name = t.name;
            c.mipmaps = levels;
            c.generateMipmaps = false;
            c.colorSpace = srgb ? THREE.SRGBColorSpace : THREE.NoColorSpace;
            c.wrapS = c.wrapT = THREE.RepeatWrapping;
            c.minFilter = THREE.LinearMipmapLinearFilter;
            c.magFilter = THREE.LinearFilter;
            c.anisotropy = 1;
            c.flipY = false;
            c.needsUpdate = true;
            return c;
        }));
    }
    return cache.get(key);
}

async function surfaceTextures(parser, cache, textures, what) {
    const out = {};
    for (const k of TEXTURE_KEYS) {
        if (textures?.[k] === undefined) throw new Error(`${what}: no "${k}" texture in the export`);
        out[k] = await texture(parser, cache, textures[k], k === 'diffuse');
    }
    return out;
}

// The geometries of one mesh (a Mesh, or a Group of primitives).
async function meshGeometries(parser, meshIndex) {
    const m = await parser.getDependency('mesh', meshIndex);
    const list = [];
    m.traverse((o) => { if (o.isMesh) list.push(o.geometry); });
    if (list.length === 0) throw new Error(`mesh ${meshIndex}: no triangles`);
    return list;
}

async function loadLevel(url) {
    const loader = new GLTFLoader();
    const gltf = await loader.loadAsync(url);
    const parser = gltf.parser;
    const json = parser.json;
    const X = json.scenes?.[json.scene ?? 0]?.extras?.scree;
    if (!X || X.format !== 'scree-level-export') throw new Error(`${url}: not a Scree level export (scenes[0].extras.scree)`);
    const scene = gltf.scene;
    scene.updateMatrixWorld(true);
    const cache = new Map();
    const deposit = [];
    for (const p of X.presets) {
        deposit.push({
            name: p.name,
            mapping: p.mapping === 'triplanar' ? 1 : 0,
            params: p.params,
            diffuse: await texture(parser, cache, p.diffuse, true, p.specular),
            normal: await texture(parser, cache, p.normal, false),
        });
    }
    const level = { X, json, scene, deposit, nodes: [], terrain: null, cameras: [], rocks: 0 };

    // Terrain: its chunks get the deposit material with the terrain's block as uniforms.
    if (X.terrain) {
        const textures = await surfaceTextures(parser, cache, X.terrain.textures, 'terrain');
        const meshes = [];
        for (let i = 0; i < json.nodes.length; ++i) {
            const nd = json.nodes[i];
            if (nd.mesh === undefined || nd.extensions?.EXT_mesh_gpu_instancing) continue;
            const prims = json.meshes[nd.mesh].primitives;
            if (!prims.every((p) => p.material === X.terrain.material)) continue;
            (await parser.getDependency('node', i)).traverse((o) => { if (o.isMesh) meshes.push(o); });
        }
        if (meshes.length === 0) throw new Error('the export has a terrain block but no terrain chunk');
        level.terrain = { meshes, textures, values: X.terrain.deposit, preset: X.terrain.preset,
                          chunks: meshes.map(terrainChunk).filter(Boolean) };
    }

    // Rocks: one node per (layer, asset, scatter cell).
    const assetGeometries = new Map();
    const assetTextures = new Map();
    const matrix = new THREE.Matrix4(), p = new THREE.Vector3(), q = new THREE.Quaternion(), s = new THREE.Vector3();
    for (let i = 0; i < json.nodes.length; ++i) {
        const nd = json.nodes[i];
        const ext = nd.extensions?.EXT_mesh_gpu_instancing;
        if (!ext) continue;
        const sc = nd.extras?.scree;
        if (!sc) throw new Error(`node "${nd.name}": instanced but no extras.scree`);
        const asset = X.assets[sc.asset];
        if (!asset) throw new Error(`node "${nd.name}": asset ${sc.asset} is not in the export`);
        if (!assetGeometries.has(sc.asset)) {
            const lods = asset.lods?.length ? asset.lods : [nd.mesh];
            assetGeometries.set(sc.asset, await Promise.all(lods.map((m) => meshGeometries(parser, m))));
            assetTextures.set(sc.asset, await surfaceTextures(parser, cache, asset.textures, `asset "${asset.name}"`));
        }
        const accessors = {};
        for (const [k, a] of Object.entries(ext.attributes)) accessors[k] = await parser.getDependency('accessor', a);
        const T = accessors.TRANSLATION, R = accessors.ROTATION, S = accessors.SCALE;
        const count = (T || R || S || Object.values(accessors)[0]).count;
        const instanceMatrix = new THREE.InstancedBufferAttribute(new Float32Array(count * 16), 16);
        const centre = new THREE.Vector3();
        const radii = new Float32Array(count), positions = new Float32Array(count * 3);
        for (let k = 0; k < count; ++k) {
            T ? p.fromBufferAttribute(T, k) : p.set(0, 0, 0);
            R ? q.fromBufferAttribute(R, k) : q.identity();
            S ? s.fromBufferAttribute(S, k) : s.set(1, 1, 1);
            matrix.compose(p, q, s).toArray(instanceMatrix.array, k * 16);
            p.toArray(positions, k * 3);
            radii[k] = (asset.radius || 1) * Math.max(Math.abs(s.x), Math.abs(s.y), Math.abs(s.z));
        }

        // Per-rock attributes, renamed a_<param>; the rest come from extras as uniforms.
        const instanceAttrs = {};
        const attrs = [];
        for (const name of Object.keys(PARAMS)) {
            const a = accessors[attributeOf(name)];
            if (!a) continue;
            instanceAttrs['a_' + name] = new THREE.InstancedBufferAttribute(a.array, a.itemSize, a.normalized);
            attrs.push(name);
        }
        let presets = [sc.deposit?.preset ?? sc.preset ?? 0];
        if (accessors._PRESET) {
            const a = accessors._PRESET;
            instanceAttrs.a_preset = new THREE.InstancedBufferAttribute(a.array, 1, false);
            presets = [...new Set(a.array)].sort((x, y) => x - y);
        }
        // The LOD test's spheres (scree-render's: the rock's position, asset radius x largest scale), in world space.
        const obj = await parser.getDependency('node', i);
        const nodeScale = obj.matrixWorld.getMaxScaleOnAxis();
        for (let k = 0; k < count; ++k) {
            p.fromArray(positions, k * 3).applyMatrix4(obj.matrixWorld).toArray(positions, k * 3);
            radii[k] *= nodeScale;
            centre.add(p);
        }
        centre.divideScalar(Math.max(count, 1));
        let extent = 0, rMin = Infinity, rMax = 0;
        for (let k = 0; k < count; ++k) {
            extent = Math.max(extent, p.fromArray(positions, k * 3).distanceTo(centre));
            rMin = Math.min(rMin, radii[k]);
            rMax = Math.max(rMax, radii[k]);
        }
        const group = new THREE.Group();
        group.name = nd.name || `node ${i}`;
        group.userData = obj.userData;
        group.position.copy(obj.position);
        group.quaternion.copy(obj.quaternion);
        group.scale.copy(obj.scale);
        const lodMeshes = assetGeometries.get(sc.asset).map((geometries) => geometries.map((source) => {
            const g = new THREE.BufferGeometry();
            for (const k of ['position', 'normal', 'tangent', 'uv']) if (source.attributes[k]) g.setAttribute(k, source.attributes[k]);
            if (source.index) g.setIndex(source.index);
            g.boundingBox = source.boundingBox;
            g.boundingSphere = source.boundingSphere;
            for (const [k, a] of Object.entries(instanceAttrs)) g.setAttribute(k, a);
            const m = new THREE.InstancedMesh(g, undefined, count);
            m.instanceMatrix = instanceMatrix;
            m.name = `${group.name} LOD`;
            group.add(m);
            return m;
        }));
        lodMeshes[0][0].computeBoundingSphere();
        for (const list of lodMeshes) for (const m of list) m.boundingSphere = lodMeshes[0][0].boundingSphere;
        (obj.parent || scene).add(group);
        obj.removeFromParent();
        const values = { ...(sc.deposit || {}) };
        level.nodes.push({ name: group.name, layer: sc.layer, asset: sc.asset, group, lodMeshes, count, attrs, values,
                           lodErrors: X.assets[sc.asset].lod_errors, errorPixels: X.assets[sc.asset].rock_error_pixels ?? 1,
                           presets, layerAttr: !!accessors._PRESET, textures: assetTextures.get(sc.asset),
                           textureIds: `a${sc.asset}`, centre, extent, rMin, rMax, positions, radii,
                           full: { matrix: instanceMatrix, attrs: instanceAttrs }, split: null, lod: -1 });
        level.rocks += count;
    }

    // Cameras (the first is the level's main).
    for (const c of X.cameras || []) {
        const nd = json.nodes[c.node];
        const obj = await parser.getDependency('node', c.node);
        obj.updateWorldMatrix(true, false);
        const persp = json.cameras?.[nd.camera]?.perspective;
        if (!persp) throw new Error(`camera "${c.name}": node ${c.node} has no perspective camera`);
        const position = new THREE.Vector3(), quaternion = new THREE.Quaternion();
        obj.matrixWorld.decompose(position, quaternion, new THREE.Vector3());
        level.cameras.push({ name: c.name, position, quaternion, fov: THREE.MathUtils.radToDeg(persp.yfov),
                             near: persp.znear, far: persp.zfar ?? 2000 });
    }
    if (level.cameras.length === 0) throw new Error('the export has no camera');
    return level;
}

// [SECTION] Materials, from the export or the panel's preset choice per layer.
const presetChoice = new Map();  // layer name -> preset index, or absent: as exported

function applyMaterials(level) {
    const P = level.deposit;
    // The layer's own block under each preset (extras: layers[].bases, terrain.bases): what
    // scree-render draws the layer with when its preset is that one.
    const basesOf = (layer, terrain) => (terrain ? level.X.terrain?.bases
        : level.X.layers?.find((l) => l.name === (layer || 'placed'))?.bases) || P.map((x) => x.params);
    const build = (base, choice, layer, terrain) => {
        if (choice === undefined) return depositMaterial(base);
        const B = basesOf(layer, terrain);
        const chosen = B[choice];
        // The chosen preset's textures, mapping and parameters; the rocks keep their texture offset
        // and rotation, and their coverage variation (shifted by the two presets' difference).
        const attrs = base.attrs.filter((n) => KEPT_ON_PRESET_CHANGE.has(n) && (n !== 'coverage' || base.layerAttr));
        const values = {};
        for (const n of Object.keys(PARAMS)) if (!attrs.includes(n)) values[n] = chosen[n];
        const shift = attrs.includes('coverage') ? B.map((x) => chosen.coverage - x.coverage) : null;
        return depositMaterial({ ...base, attrs, values, presets: [choice], layerConst: choice, shift });
    };
    for (const node of level.nodes) {
        const base = { instanced: true, attrs: node.attrs, values: node.values, presets: node.presets,
                       layerAttr: node.layerAttr, layerConst: node.layerAttr ? -1 : node.presets[0], shift: null,
                       textures: node.textures, textureIds: node.textureIds, deposit: P };
        const m = build(base, presetChoice.get(node.layer), node.layer, false);
        for (const list of node.lodMeshes) for (const mesh of list) mesh.material = m;
    }
    if (level.terrain) {
        const t = level.terrain;
        const base = { instanced: false, attrs: [], values: t.values, presets: [t.preset], layerAttr: false,
                       layerConst: t.preset, shift: null, textures: t.textures, textureIds: 'terrain', deposit: P };
        const m = build(base, presetChoice.get('terrain'), 'terrain', true);
        for (const mesh of t.meshes) mesh.material = m;
    }
}

// [SECTION] Terrain LOD, as scree-render's (render/TerrainPatches.cpp, terrain.vert): a chunk is a
// grid of 64 quads a side; LOD l takes every 2^l-th post of it (the export's vertices: full-resolution
// normals and tangents), triangulated as the renderer's patch, with "skirts" hanging 2 * spacing *
// 2^l below the edges so that a coarser neighbour opens no crack. A chunk whose mesh is not such a
// grid keeps its one mesh.
const TERRAIN_LODS = 4, TERRAIN_CHUNK_QUADS = 64;  // render/Renderer.h: kTerrainLodCount, kTerrainChunkQuads
function terrainChunk(mesh) {
    const g = mesh.geometry, P = g.attributes.position;
    const q = Math.round(Math.sqrt(P.count)) - 1;
    if (q !== TERRAIN_CHUNK_QUADS || (q + 1) * (q + 1) !== P.count) return null;
    const spacing = P.getX(1) - P.getX(0);
    if (!(spacing > 0) || Math.abs(P.getZ(q + 1) - P.getZ(0) - spacing) > 1e-4 * spacing) return null;
    const src = ['position', 'normal', 'tangent', 'uv'].filter((k) => g.attributes[k]);
    const lods = [];
    for (let l = 0; l < TERRAIN_LODS; ++l) {
        const stride = 1 << l, n = q / stride;
        const verts = [];  // [post index, skirt]
        for (let j = 0; j <= n; ++j) for (let i = 0; i <= n; ++i) verts.push([j * stride * (q + 1) + i * stride, 0]);
        const id = (i, j) => j * (n + 1) + i;
        const idx = [];
        for (let j = 0; j < n; ++j)
            for (let i = 0; i < n; ++i) {
                const a = id(i, j), b = id(i + 1, j), c = id(i, j + 1), e = id(i + 1, j + 1);
                idx.push(a, c, b, b, c, e);
            }
        const border = (at) => {
            for (let k = 0; k < n; ++k) {
                const [p0, p1] = [at(k), at(k + 1)];
                const t0 = id(...p0), t1 = id(...p1), s0 = verts.length, s1 = s0 + 1;
                verts.push([verts[t0][0], 1], [verts[t1][0], 1]);
                idx.push(t0, s0, t1, t1, s0, s1, t0, t1, s0, t1, s1, s0);
            }
        };
        border((k) => [k, 0]);
        border((k) => [k, n]);
        border((k) => [0, k]);
        border((k) => [n, k]);
        const geometry = new THREE.BufferGeometry();
        for (const k of src) {
            const a = g.attributes[k], out = new Float32Array(verts.length * a.itemSize);
            verts.forEach(([v], o) => { for (let c = 0; c < a.itemSize; ++c) out[o * a.itemSize + c] = a.getComponent(v, c); });
            geometry.setAttribute(k, new THREE.BufferAttribute(out, a.itemSize));
        }
        const pos = geometry.attributes.position;
        verts.forEach(([, skirt], o) => { if (skirt) pos.setY(o, pos.getY(o) - 2 * spacing * stride); });
        geometry.setIndex(idx);
        geometry.computeBoundingSphere();
        lods.push(geometry);
    }
    g.computeBoundingBox();
    const box = g.boundingBox.clone();
    box.min.y -= 2 * spacing * (1 << (TERRAIN_LODS - 1));
    return { mesh, lods, box, worldChunk: q * spacing, lod: -1 };
}

// Instance buffers: { matrix, attrs: { a_<param>: InstancedBufferAttribute } }.
function cloneInstances(from, count) {
    const copy = (a) => new THREE.InstancedBufferAttribute(new a.array.constructor(count * a.itemSize), a.itemSize, a.normalized);
    const attrs = {};
    for (const [k, a] of Object.entries(from.attrs)) attrs[k] = copy(a);
    return { matrix: copy(from.matrix), attrs };
}
function copyInstance(from, k, to, o) {
    for (const [f, t] of [[from.matrix, to.matrix], ...Object.keys(from.attrs).map((n) => [from.attrs[n], to.attrs[n]])]) {
        const w = f.itemSize;
        for (let c = 0; c < w; ++c) t.array[o * w + c] = f.array[k * w + c];
    }
}
function touchInstances(buffers, n) {
    for (const a of [buffers.matrix, ...Object.values(buffers.attrs)]) {
        a.clearUpdateRanges();
        a.addUpdateRange(0, Math.max(n, 1) * a.itemSize);
        a.needsUpdate = true;
    }
}
function bindInstances(mesh, buffers, n) {
    mesh.visible = n > 0;
    mesh.count = n;
    if (mesh.instanceMatrix !== buffers.matrix) mesh.instanceMatrix = buffers.matrix;
    for (const [k, a] of Object.entries(buffers.attrs)) if (mesh.geometry.attributes[k] !== a) mesh.geometry.setAttribute(k, a);
}

// [SECTION] LOD: rocks per node, by a rock's projected radius at the node's nearest point; terrain
// chunks by the projected size of a chunk at its nearest point (scree-render's rules).
function updateLods(level, camera, heightPx) {
    const pixelsPerRadian = 0.5 * heightPx / Math.tan(THREE.MathUtils.degToRad(camera.fov) * 0.5);
    const near = new THREE.Vector3();
    for (const c of level.terrain?.chunks || []) {
        const d = c.box.clampPoint(camera.position, near).distanceTo(camera.position);
        const px = c.worldChunk / Math.max(d, 1e-3) * pixelsPerRadian;
        let lod = 0;
        while (lod + 1 < TERRAIN_LODS && px < 320 / (1 << lod)) ++lod;
        if (lod !== c.lod) c.mesh.geometry = c.lods[(c.lod = lod)];
    }
    // Rocks: a node whose rocks all fall in one LOD draws its own buffers at that LOD; one that
    // straddles a threshold is split, rock by rock, into per-LOD copies of its instance buffers.
    const counts = [];
    const cam = camera.position;
    for (const node of level.nodes) {
        const nl = node.lodMeshes.length;
        while (counts.length < nl) counts.push(0);
        // scree-render's pick: the coarsest LOD whose error (relative to the radius) projects
        // within rock_error_pixels for a rock of projected radius px; an export without the
        // errors gets the old rule (60 / 20 px).
        const errors = node.lodErrors, budget = node.errorPixels;
        const lodOf = errors ? (px) => {
            let l = 0;
            while (l + 1 < nl && errors[l + 1] * px <= budget) ++l;
            return l;
        } : (px) => Math.min(px > 60 ? 0 : px > 20 ? 1 : 2, nl - 1);
        const dc = cam.distanceTo(node.centre);
        const fine = lodOf(node.rMax / Math.max(dc - node.extent, 1e-3) * pixelsPerRadian);
        const coarse = lodOf(node.rMin / Math.max(dc + node.extent, 1e-3) * pixelsPerRadian);
        if (fine === coarse) {
            counts[fine] += node.count;
            if (node.lod === fine) continue;
            node.lod = fine;
            node.lodMeshes.forEach((list, l) => { for (const m of list) bindInstances(m, node.full, l === fine ? node.count : 0); });
            continue;
        }
        node.lod = -1;
        if (!node.split) node.split = node.lodMeshes.map(() => cloneInstances(node.full, node.count));
        const n = node.lodMeshes.map(() => 0);
        const P = node.positions;
        for (let k = 0; k < node.count; ++k) {
            const dx = P[3 * k] - cam.x, dy = P[3 * k + 1] - cam.y, dz = P[3 * k + 2] - cam.z;
            const l = lodOf(node.radii[k] / Math.max(Math.sqrt(dx * dx + dy * dy + dz * dz), 1e-3) * pixelsPerRadian);
            copyInstance(node.full, k, node.split[l], n[l]++);
        }
        node.lodMeshes.forEach((list, l) => {
            counts[l] += n[l];
            for (const m of list) bindInstances(m, node.split[l], n[l]);
            touchInstances(node.split[l], n[l]);
        });
    }
    return counts;
}

// [SECTION] Directions as azimuth (degrees from +Z towards +X) and elevation.
const toAzEl = (v) => [THREE.MathUtils.radToDeg(Math.atan2(v.x, v.z)), THREE.MathUtils.radToDeg(Math.asin(THREE.MathUtils.clamp(v.y, -1, 1)))];
function fromAzEl(az, el, out) {
    const a = THREE.MathUtils.degToRad(az), e = THREE.MathUtils.degToRad(el);
    return out.set(Math.cos(e) * Math.sin(a), Math.sin(e), Math.cos(e) * Math.cos(a));
}

// [SECTION] Present: as scree-render, the frame is drawn linear into a multisampled half-float
// target (MSAA resolves linear values), then one pass applies the exposure and the tone curve
// (shaded view only; the debug views are data) and encodes sRGB into the canvas. Three adds
// nothing: its ShaderMaterials write their output untouched.
function presentPass() {
    const material = new THREE.ShaderMaterial({
        name: 'scree present',
        glslVersion: THREE.GLSL3,
        depthTest: false,
        depthWrite: false,
        uniforms: { uLinear: { value: null }, uView: shared.uView, uExposure: shared.uExposure, uTonemap: shared.uTonemap },
        vertexShader: /* glsl */ `
out vec2 vUv;
void main() {
    vUv = uv;
    gl_Position = vec4(position.xy, 0.0, 1.0);
}`,
        fragmentShader: /* glsl */ `
uniform sampler2D uLinear;
uniform int uView;
uniform float uExposure;
uniform int uTonemap;
in vec2 vUv;
layout(location = 0) out vec4 outColor;
vec3 acesFit(vec3 v) {  // render/Output.cpp's tone curve (Narkowicz 2015)
    v = max(v, vec3(0.0)) * 0.6;
    return clamp((v * (2.51 * v + 0.03)) / (v * (2.43 * v + 0.59) + 0.14), 0.0, 1.0);
}
vec3 encodeSrgb(vec3 c) {
    c = clamp(c, 0.0, 1.0);
    return mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
}
void main() {
    vec3 c = texture(uLinear, vUv).rgb;
    if (uView == 0) {
        c *= uExposure;
        if (uTonemap == 1) c = acesFit(c);
    }
    outColor = vec4(encodeSrgb(c), 1.0);
}`,
    });
    const quad = new THREE.Mesh(new THREE.PlaneGeometry(2, 2), material);
    quad.frustumCulled = false;
    const scene = new THREE.Scene();
    scene.add(quad);
    return { scene, camera: new THREE.OrthographicCamera(-1, 1, 1, -1, 0, 1), material };
}

// [SECTION] The page
async function main() {
    const lawResponse = await fetch('deposit_law.glsl');
    if (!lawResponse.ok) throw new Error(`deposit_law.glsl: HTTP ${lawResponse.status}`);
    depositLawSource = await lawResponse.text();

    const renderer = new THREE.WebGLRenderer({ antialias: false, powerPreference: 'high-performance' });
    if (!renderer.capabilities.isWebGL2) throw new Error('WebGL 2 is not available');
    if (!renderer.extensions.has('EXT_color_buffer_float') && !renderer.extensions.has('EXT_color_buffer_half_float'))
        throw new Error('WebGL 2 without EXT_color_buffer_float: no linear (half-float) render target');
    renderer.outputColorSpace = THREE.SRGBColorSpace;  // the present pass writes encoded values itself
    renderer.toneMapping = THREE.NoToneMapping;
    const linear = new THREE.WebGLRenderTarget(1, 1, { type: THREE.HalfFloatType, samples: 4, depthBuffer: true });
    const present = presentPass();
    present.material.uniforms.uLinear.value = linear.texture;
    renderer.debug.onShaderError = (gl, program, vs, fs) => {
        // The compiler's messages, each with its source line.
        const explain = (shader, stage) => {
            const log = (gl.getShaderInfoLog(shader) || '').trim();
            if (!log) return '';
            const src = gl.getShaderSource(shader).split('\n');
            return log.split('\n').map((l) => {
                const m = /ERROR: \d+:(\d+):/.exec(l);
                return `${stage} ${l}` + (m && src[m[1] - 1] ? `\n    > ${src[m[1] - 1].trim()}` : '');
            }).join('\n');
        };
        const logs = [explain(fs, 'fragment'), explain(vs, 'vertex')].filter(Boolean);
        fail('deposit shader: ' + (logs.join('\n') || (gl.getProgramInfoLog(program) || 'link failed').trim()));
    };
    renderer.setPixelRatio(fixedSize ? 1 : window.devicePixelRatio);
    if (fixedSize) renderer.setSize(options.width, options.height);
    else renderer.setSize(window.innerWidth, window.innerHeight);
    document.body.prepend(renderer.domElement);

    const status = document.getElementById('status');
    status.textContent = 'loading level.glb…';
    const tLoad = performance.now();
    const level = await loadLevel('level.glb');
    window.screeTimings = { load: (performance.now() - tLoad) / 1000 };
    const X = level.X;
    const scene = level.scene;
    shared.uSunColor.value.fromArray(X.sun.color).multiplyScalar(X.sun.intensity);
    shared.uSkyColor.value.fromArray(X.sky.color).multiplyScalar(X.sky.intensity);
    shared.uGroundColor.value.fromArray(X.sky.ground_color).multiplyScalar(X.sky.intensity);
    shared.uSunDirection.value.fromArray(X.sun.direction).normalize();
    shared.uExposure.value = X.render?.exposure ?? 1;
    shared.uTonemap.value = (X.render?.tonemap ?? 'aces') === 'aces' ? 1 : 0;
    applyMaterials(level);

    const size = () => (fixedSize ? [options.width, options.height] : [window.innerWidth, window.innerHeight]);
    const camera = new THREE.PerspectiveCamera(45, size()[0] / size()[1], 0.1, 1000);
    const controls = new OrbitControls(camera, renderer.domElement);
    let dirty = true;
    const invalidate = () => { dirty = true; };
    controls.addEventListener('change', invalidate);

    const centre = new THREE.Box3().setFromObject(scene).getCenter(new THREE.Vector3());
    const setCamera = (name) => {
        const c = level.cameras.find((x) => x.name === name);
        if (!c) throw new Error(`no camera named "${name}" (the level has: ${level.cameras.map((x) => x.name).join(', ')})`);
        camera.position.copy(c.position);
        camera.quaternion.copy(c.quaternion);
        camera.fov = c.fov;
        camera.near = c.near;
        camera.far = c.far;
        camera.updateProjectionMatrix();
        // Orbit about a point ahead, as far as the level's centre (the view itself is untouched).
        const ahead = new THREE.Vector3(0, 0, -1).applyQuaternion(camera.quaternion);
        const dist = Math.max(5, centre.distanceTo(camera.position));
        controls.target.copy(camera.position).addScaledVector(ahead, dist);
        invalidate();
    };
    setCamera(options.camera || level.cameras[0].name);

    const background = new THREE.Color();
    const setBackground = () => {  // linear, as the target: the sky's background, or black for the debug views
        const b = options.view !== 0 ? [0, 0, 0] : X.sky.background;
        background.setRGB(b[0], b[1], b[2], THREE.LinearSRGBColorSpace);
        renderer.setClearColor(background, 1);
        shared.uView.value = options.view;
        invalidate();
    };
    setBackground();

    let flyButton = null;
    // Fly navigation: WASD (Q/E down/up, Shift faster), drag to look.
    const fly = { on: false, keys: new Set(), yaw: 0, pitch: 0, speed: Math.max(4, (X.terrain?.size ?? 100) / 12) };
    const euler = new THREE.Euler(0, 0, 0, 'YXZ');
    const setFly = (on) => {
        fly.on = on;
        controls.enabled = !on;
        if (on) {
            euler.setFromQuaternion(camera.quaternion, 'YXZ');
            fly.yaw = euler.y;
            fly.pitch = euler.x;
        } else {
            const ahead = new THREE.Vector3(0, 0, -1).applyQuaternion(camera.quaternion);
            controls.target.copy(camera.position).addScaledVector(ahead, Math.max(5, controls.getDistance()));
            controls.update();
        }
        if (flyButton) flyButton.textContent = on ? 'Fly (F): on' : 'Fly (F): off';
    };
    window.addEventListener('keydown', (e) => {
        if (e.target instanceof HTMLSelectElement || (e.target instanceof HTMLInputElement && e.target.type !== 'range' && e.target.type !== 'checkbox')) return;
        if (e.code === 'KeyF') setFly(!fly.on);
        else fly.keys.add(e.code);
    });
    window.addEventListener('keyup', (e) => fly.keys.delete(e.code));
    window.addEventListener('blur', () => fly.keys.clear());
    let drag = null;
    renderer.domElement.addEventListener('pointerdown', (e) => { if (fly.on) drag = [e.clientX, e.clientY]; });
    window.addEventListener('pointerup', () => { drag = null; });
    window.addEventListener('pointermove', (e) => {
        if (!fly.on || !drag) return;
        fly.yaw -= (e.clientX - drag[0]) * 0.004;
        fly.pitch = THREE.MathUtils.clamp(fly.pitch - (e.clientY - drag[1]) * 0.004, -1.55, 1.55);
        drag = [e.clientX, e.clientY];
        camera.quaternion.setFromEuler(euler.set(fly.pitch, fly.yaw, 0, 'YXZ'));
        invalidate();
    });

    // The panel.
    const panel = document.getElementById('panel');
    if (options.ui) {
        panel.hidden = false;
        const el = (tag, props = {}, ...kids) => {
            const e = Object.assign(document.createElement(tag), props);
            e.append(...kids);
            return e;
        };
        const section = (title) => { const f = el('fieldset', {}, el('legend', { textContent: title })); panel.append(f); return f; };
        const select = (parent, label, items, value, onChange) => {
            const s = el('select', {}, ...items.map(([v, t]) => el('option', { value: v, textContent: t })));
            s.value = value;
            s.addEventListener('change', () => onChange(s.value));
            parent.append(el('label', {}, label, s));
            return s;
        };
        const slider = (parent, label, min, max, step, value, onInput) => {
            const out = el('output', { textContent: String(value) });
            const r = el('input', { type: 'range', min, max, step, value });
            r.addEventListener('input', () => { out.textContent = r.value; onInput(parseFloat(r.value)); invalidate(); });
            parent.append(el('label', {}, label, r, out));
            return r;
        };
        panel.append(el('h1', { textContent: 'Scree level' }));
        const view = section('View');
        select(view, 'Camera', level.cameras.map((c) => [c.name, c.name]), options.camera || level.cameras[0].name, (n) => setCamera(n));
        select(view, 'Show', VIEWS.map((v, i) => [String(i), v]), String(options.view), (v) => { options.view = Number(v); setBackground(); });
        flyButton = el('button', { textContent: 'Fly (F): off' });
        flyButton.addEventListener('click', () => setFly(!fly.on));
        view.append(el('label', {}, 'Navigation', flyButton));

        const dep = section('Deposit');
        slider(dep, 'Coverage shift', -1, 1, 0.01, 0, (v) => { shared.uCoverageOffset.value = v; });
        const over = el('input', { type: 'checkbox' });
        dep.append(el('label', {}, 'Override direction', over));
        const d = shared.uDirectionOverride.value;
        let [daz, del] = [0, 90];
        const setDir = () => { fromAzEl(daz, del, d); d.w = over.checked ? 1 : 0; invalidate(); };
        over.addEventListener('change', setDir);
        slider(dep, 'Azimuth', -180, 180, 1, daz, (v) => { daz = v; setDir(); });
        slider(dep, 'Elevation', -90, 90, 1, del, (v) => { del = v; setDir(); });

        const pre = section('Preset per layer');
        const layers = [...new Set(level.nodes.map((n) => n.layer))];
        if (level.terrain) layers.unshift('terrain');
        for (const L of layers) {
            select(pre, L, [['', 'as exported'], ...level.deposit.map((p, i) => [String(i), p.name])], '', (v) => {
                if (v === '') presetChoice.delete(L);
                else presetChoice.set(L, Number(v));
                applyMaterials(level);
                invalidate();
            });
        }

        const sun = section('Sun');
        let [saz, sel] = toAzEl(shared.uSunDirection.value);
        const setSun = () => fromAzEl(saz, sel, shared.uSunDirection.value);
        slider(sun, 'Azimuth', -180, 180, 1, Math.round(saz), (v) => { saz = v; setSun(); });
        slider(sun, 'Elevation', -10, 90, 1, Math.round(sel), (v) => { sel = v; setSun(); });
        panel.append(el('div', { className: 'hint', textContent: 'Orbit: drag, wheel, right-drag. Fly: F, then WASD, Q/E, Shift, drag to look.' }));
    }

    window.addEventListener('resize', () => {
        if (fixedSize) return;
        renderer.setSize(window.innerWidth, window.innerHeight);
        invalidate();
    });

    let lodCounts = [0], sceneDraws = 0;
    const render = () => {
        const [w, h] = size();
        if (camera.aspect !== w / h) { camera.aspect = w / h; camera.updateProjectionMatrix(); }
        const buffer = renderer.getDrawingBufferSize(new THREE.Vector2());
        if (linear.width !== buffer.x || linear.height !== buffer.y) linear.setSize(buffer.x, buffer.y);
        lodCounts = updateLods(level, camera, buffer.y);
        renderer.setRenderTarget(linear);
        renderer.render(scene, camera);
        sceneDraws = renderer.info.render.calls;
        renderer.setRenderTarget(null);
        renderer.render(present.scene, present.camera);
    };
    renderer.setRenderTarget(linear);
    renderer.compile(scene, camera);
    renderer.setRenderTarget(null);

    window.screeReadPixels = () => {
        render();
        const gl = renderer.getContext();
        const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
        const raw = new Uint8Array(w * h * 4);
        gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, raw);
        const data = new Array(w * h * 4);
        for (let y = 0; y < h; ++y) {  // GL rows are bottom-up
            const from = (h - 1 - y) * w * 4, to = y * w * 4;
            for (let i = 0; i < w * 4; ++i) data[to + i] = raw[from + i];
        }
        return { width: w, height: h, data };
    };

    let last = performance.now(), frameMs = 0, first = true;
    const loop = (now) => {
        const dt = Math.min((now - last) / 1000, 0.1);
        last = now;
        if (fly.on && fly.keys.size) {
            const k = (c) => (fly.keys.has(c) ? 1 : 0);
            const move = new THREE.Vector3(k('KeyD') - k('KeyA'), k('KeyE') - k('KeyQ'), k('KeyS') - k('KeyW'));
            if (move.lengthSq() > 0) {
                const fast = fly.keys.has('ShiftLeft') || fly.keys.has('ShiftRight') ? 4 : 1;
                camera.position.addScaledVector(move.normalize().applyQuaternion(camera.quaternion), fly.speed * fast * dt);
                invalidate();
            }
        }
        if (dirty) {
            dirty = false;
            const t0 = performance.now();
            render();
            frameMs = performance.now() - t0;
            status.textContent = `${level.rocks.toLocaleString()} rocks in ${level.nodes.length} nodes · LOD ${lodCounts.join(' / ')} · ` +
                `${sceneDraws} draws · ${frameMs.toFixed(0)} ms`;
            if (first) {
                first = false;
                // A one-pixel read waits for the frame (finish() does not, in Chromium).
                const gl = renderer.getContext();
                gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
                window.screeTimings.first_frame = (performance.now() - t0) / 1000;
                if (!options.ui) status.hidden = true;
                if (!window.screeError) window.screeReady = true;
            }
        }
        requestAnimationFrame(loop);
    };
    requestAnimationFrame(loop);
}

main().catch(fail);
