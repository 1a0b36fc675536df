/**
 * The 3D view: a three.js renderer filling its container, a Y-up perspective camera with orbit
 * controls, the grid and axes, and the layers that draw the scene. It renders on demand: a scene
 * change, a frame change, a camera move or a resize marks it dirty, and `renderIfNeeded` (called
 * once per animation frame by the app) draws at most once.
 */
import {
  AxesHelper,
  Color,
  DirectionalLight,
  GridHelper,
  HemisphereLight,
  PerspectiveCamera,
  Scene as ThreeScene,
  Vector2,
  Vector3,
  WebGLRenderer,
} from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import type { Vec3 } from '../core/vector';
import type { Quaternion, Scene } from '../sim/scene';
import type { LayerContext, SceneLayer } from './layer';
import { fromVector3, toThreeQuaternion, toVector3 } from './three-adapter';

/** A layer that also wants to know the camera just before each render (screen-sized handles). */
export interface CameraAwareLayer extends SceneLayer {
  beforeRender(camera: PerspectiveCamera, target: Vector3): void;
}

const isCameraAware = (layer: SceneLayer): layer is CameraAwareLayer =>
  typeof (layer as Partial<CameraAwareLayer>).beforeRender === 'function';

export interface CameraView {
  readonly position: Vec3;
  readonly target: Vec3;
}

export const BACKGROUND_COLOR = 0xf4f5f7;

/**
 * A scene camera's view for the picture-in-picture inset (issue 10): where it is, its three.js
 * orientation [w, x, y, z] (looking along −z), its vertical field of view, and whether it takes
 * the inset (the orbit view stays main) or the main view (the orbit view goes to the inset).
 */
export interface InsetView {
  readonly position: Vec3;
  readonly orientation: Quaternion;
  readonly fovDegrees: number;
  readonly placement: 'inset' | 'main';
}

/** The inset's width as a fraction of the view's, and its aspect (width / height). */
export const INSET_WIDTH_FRACTION = 0.32;
export const INSET_ASPECT = 4 / 3;
/** The three.js layer of gizmos only the orbit view shows (camera frustums). */
export const ORBIT_ONLY_LAYER = 1;

/** Where the inset is, in drawing-buffer pixels from the bottom left (bottom-right corner). */
export function insetRectangle(
  width: number,
  height: number,
): { x: number; y: number; width: number; height: number } {
  const margin = Math.round(Math.min(width, height) * 0.02);
  const w = Math.max(1, Math.round(width * INSET_WIDTH_FRACTION));
  const h = Math.max(1, Math.min(height - 2 * margin, Math.round(w / INSET_ASPECT)));
  return { x: width - w - margin, y: margin, width: w, height: h };
}

/** The renderer string of a WebGL context (unmasked where the browser allows). */
function rendererName(gl: WebGLRenderingContext | WebGL2RenderingContext): string {
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  return String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
}

const SOFTWARE_RENDERER = /swiftshader|llvmpipe|software/i;

/**
 * True for a CPU rasterizer (SwiftShader, llvmpipe): there multisampling multiplies the cost of
 * every pixel, so the view goes without it and stays interactive.
 */
export function isSoftwareRenderer(renderer: WebGLRenderer): boolean {
  return SOFTWARE_RENDERER.test(rendererName(renderer.getContext()));
}

/**
 * The renderer, multisampled unless the rasterizer is a CPU one. The context is first created
 * without multisampling, which is what a software rasterizer keeps, so there it is the only
 * context the page creates (each costs ~100 ms in SwiftShader); on a GPU it is let go and a
 * multisampled one made (a few milliseconds there).
 */
function createRenderer(antialias: boolean): WebGLRenderer {
  const canvas = document.createElement('canvas');
  // three.js's own defaults, so the renderer can take this context as its own.
  const context = canvas.getContext('webgl2', {
    alpha: false,
    depth: true,
    stencil: false,
    antialias: false,
    premultipliedAlpha: true,
    preserveDrawingBuffer: false,
    powerPreference: 'default',
  });
  if (context === null) return new WebGLRenderer({ antialias }); // three reports the failure
  if (!antialias || SOFTWARE_RENDERER.test(rendererName(context))) {
    return new WebGLRenderer({ canvas, context });
  }
  context.getExtension('WEBGL_lose_context')?.loseContext();
  return new WebGLRenderer({ antialias: true });
}

export class Viewport {
  readonly renderer: WebGLRenderer;
  readonly camera: PerspectiveCamera;
  readonly controls: OrbitControls;
  readonly root = new ThreeScene();
  readonly grid = new GridHelper(20, 20, 0x9aa3ad, 0xd5d9de);
  readonly axes = new AxesHelper(1.5);
  /** How many times the view has been drawn; tests and the benchmark read it. */
  frames = 0;

  readonly #container: HTMLElement;
  readonly #layers: SceneLayer[] = [];
  readonly #resizeObserver: ResizeObserver;
  readonly #renderListeners = new Set<() => void>();
  #dirty = true;
  readonly #size = new Vector2();
  /** Whether the drawing buffer has been given the container's size yet (see the constructor). */
  #sized = false;
  /** The camera of the picture-in-picture view (issue 10), placed from `#insetSource`. */
  readonly insetCamera = new PerspectiveCamera(50, INSET_ASPECT, 0.01, 500);
  #insetSource: (() => InsetView | null) | null = null;
  /** The inset drawn by the last render, in drawing-buffer pixels (null: none); for tests. */
  lastInset: { x: number; y: number; width: number; height: number } | null = null;

  constructor(container: HTMLElement, options: { antialias?: boolean } = {}) {
    this.#container = container;
    this.renderer = createRenderer(options.antialias ?? true);
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.renderer.domElement.classList.add('viewport__canvas');
    this.renderer.domElement.setAttribute('aria-label', '3D view of the scene');
    this.renderer.domElement.setAttribute('role', 'img');
    container.append(this.renderer.domElement);

    this.root.background = new Color(BACKGROUND_COLOR);
    this.camera = new PerspectiveCamera(45, 1, 0.01, 500);
    this.camera.position.set(4, 4, 6);
    this.camera.layers.enable(ORBIT_ONLY_LAYER);
    // Soft sky/ground light plus one key light from above: shapes read without harsh shadows.
    const key = new DirectionalLight(0xffffff, 1.6);
    key.position.set(3, 10, 6);
    this.root.add(this.grid, this.axes, new HemisphereLight(0xffffff, 0x8090a0, 2.2), key);
    // The grid sits a hair below y = 0 so curves drawn in the XZ plane are not z-fighting it.
    this.grid.position.y = -0.001;

    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.enableDamping = false;
    this.controls.addEventListener('change', () => this.requestRender());

    // The drawing buffer is sized at the first resize or draw, not here: the page around the
    // view may still be laid out, and every resize reallocates it (tens of milliseconds in
    // software WebGL).
    this.#resizeObserver = new ResizeObserver(() => this.resize());
    this.#resizeObserver.observe(container);
  }

  get canvas(): HTMLCanvasElement {
    return this.renderer.domElement;
  }

  addLayer(layer: SceneLayer): void {
    this.#layers.push(layer);
    this.root.add(layer.object);
    this.requestRender();
  }

  /** Brings every layer up to date with the scene value and the current frame. */
  update(scene: Scene, frame: number, context: LayerContext): void {
    this.grid.visible = scene.view.grid;
    this.axes.visible = scene.view.axes;
    for (const layer of this.#layers) layer.update(scene, frame, context);
    this.requestRender();
  }

  requestRender(): void {
    this.#dirty = true;
  }

  /** Draws if anything changed since the last draw; returns whether it drew. */
  renderIfNeeded(): boolean {
    if (!this.#dirty) return false;
    this.render();
    return true;
  }

  render(): void {
    if (!this.#sized) this.resize();
    this.#dirty = false;
    for (const layer of this.#layers) {
      if (isCameraAware(layer)) layer.beforeRender(this.camera, this.controls.target);
    }
    this.#renderViews();
    this.frames += 1;
    for (const listener of this.#renderListeners) listener();
  }

  /** Where the inset's camera comes from (read at every render); null removes the inset. */
  setInsetSource(source: (() => InsetView | null) | null): void {
    this.#insetSource = source;
    this.requestRender();
  }

  /** The main view, then the inset by scissor and viewport in the bottom-right corner. */
  #renderViews(): void {
    const inset = this.#insetSource?.() ?? null;
    this.lastInset = null;
    if (inset === null) {
      this.renderer.render(this.root, this.camera);
      return;
    }
    const camera = this.insetCamera;
    toVector3(inset.position, camera.position);
    toThreeQuaternion(inset.orientation, camera.quaternion);
    camera.fov = inset.fovDegrees;
    const size = this.renderer.getDrawingBufferSize(this.#size);
    const rect = insetRectangle(size.x, size.y);
    const [main, small] =
      inset.placement === 'main' ? [camera, this.camera] : [this.camera, camera];
    camera.aspect = inset.placement === 'main' ? size.x / size.y : rect.width / rect.height;
    camera.updateProjectionMatrix();
    this.renderer.render(this.root, main);
    const ratio = this.renderer.getPixelRatio();
    const smallAspect = small.aspect;
    small.aspect = rect.width / rect.height;
    small.updateProjectionMatrix();
    this.renderer.setScissorTest(true);
    this.renderer.setScissor(
      rect.x / ratio,
      rect.y / ratio,
      rect.width / ratio,
      rect.height / ratio,
    );
    this.renderer.setViewport(
      rect.x / ratio,
      rect.y / ratio,
      rect.width / ratio,
      rect.height / ratio,
    );
    this.renderer.render(this.root, small);
    this.renderer.setScissorTest(false);
    this.renderer.setViewport(0, 0, size.x / ratio, size.y / ratio);
    small.aspect = smallAspect;
    small.updateProjectionMatrix();
    this.lastInset = rect;
  }

  onRender(listener: () => void): () => void {
    this.#renderListeners.add(listener);
    return () => this.#renderListeners.delete(listener);
  }

  resize(): void {
    const width = Math.max(1, this.#container.clientWidth);
    const height = Math.max(1, this.#container.clientHeight);
    // Setting a canvas's size, even to the same value, reallocates its drawing buffer (hundreds of
    // milliseconds in software WebGL): the observer's first call, at the size the constructor
    // already set, must not do it again.
    const size = this.renderer.getSize(this.#size);
    if (
      this.#sized &&
      size.x === width &&
      size.y === height &&
      this.camera.aspect === width / height
    ) {
      return;
    }
    this.#sized = true;
    this.renderer.setSize(width, height, false);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    this.requestRender();
  }

  setCameraView(view: CameraView): void {
    toVector3(view.position, this.camera.position);
    toVector3(view.target, this.controls.target);
    // lookAt, not controls.update(): the orbit's spherical round trip would move the camera by
    // an ulp, and the scene (and its link) would no longer hold exactly the camera it was opened with.
    this.camera.lookAt(this.controls.target);
    this.requestRender();
  }

  cameraView(): CameraView {
    return {
      position: fromVector3(this.camera.position),
      target: fromVector3(this.controls.target),
    };
  }

  /** Normalized device coordinates of a pointer position, written into `out`. */
  pointerToNdc(clientX: number, clientY: number, out: Vector2): Vector2 {
    const rect = this.canvas.getBoundingClientRect();
    return out.set(
      ((clientX - rect.left) / rect.width) * 2 - 1,
      -((clientY - rect.top) / rect.height) * 2 + 1,
    );
  }

  dispose(): void {
    this.#resizeObserver.disconnect();
    this.controls.dispose();
    for (const layer of this.#layers) layer.dispose();
    this.grid.dispose();
    this.axes.dispose();
    this.renderer.dispose();
    this.canvas.remove();
  }
}
