/**
 * Text labels in the 3D view: a sprite (always facing the camera) showing text drawn on a canvas.
 * Used to name the ghosts and the two orientation pictures, so each is labelled where it is drawn.
 */
import { CanvasTexture, LinearFilter, Sprite, SpriteMaterial, SRGBColorSpace } from 'three';

const FONT_PIXELS = 40;
const PADDING_PIXELS = 10;

export interface TextLabel {
  readonly sprite: Sprite;
  /** Redraw the text (cheap when unchanged). */
  setText(text: string): void;
  /** World height of one line of text. */
  setHeight(height: number): void;
  dispose(): void;
}

/**
 * A label of one or more lines (split at '\n'), `color` a CSS colour. The sprite's width follows
 * the text so the letters keep their proportions. Without a 2D canvas context (never in a real
 * browser) the label stays blank instead of failing.
 */
export function createTextLabel(text: string, color = '#1d2733', height = 0.2): TextLabel {
  const canvas = document.createElement('canvas');
  const texture = new CanvasTexture(canvas);
  texture.colorSpace = SRGBColorSpace;
  texture.minFilter = LinearFilter;
  const material = new SpriteMaterial({ map: texture, transparent: true, depthWrite: false });
  const sprite = new Sprite(material);
  sprite.renderOrder = 10;
  let current = '';
  let lineHeight = height;
  let lines = 1;
  let aspect = 1;

  const resize = (): void => {
    sprite.scale.set(lineHeight * lines * aspect, lineHeight * lines, 1);
  };

  const draw = (next: string): void => {
    current = next;
    const context = canvas.getContext('2d');
    const split = next.split('\n');
    lines = split.length;
    if (!context) return;
    const font = `600 ${FONT_PIXELS}px system-ui, sans-serif`;
    context.font = font;
    const width = Math.max(1, ...split.map((line) => context.measureText(line).width));
    canvas.width = Math.ceil(width + 2 * PADDING_PIXELS);
    canvas.height = Math.ceil(lines * FONT_PIXELS * 1.25 + 2 * PADDING_PIXELS);
    context.font = font;
    context.textBaseline = 'top';
    context.fillStyle = 'rgba(255, 255, 255, 0.78)';
    context.fillRect(0, 0, canvas.width, canvas.height);
    context.fillStyle = color;
    split.forEach((line, i) =>
      context.fillText(line, PADDING_PIXELS, PADDING_PIXELS + i * FONT_PIXELS * 1.25),
    );
    aspect = canvas.width / canvas.height;
    texture.needsUpdate = true;
    resize();
  };

  draw(text);
  return {
    sprite,
    setText(next) {
      if (next !== current) draw(next);
    },
    setHeight(next) {
      lineHeight = next;
      resize();
    },
    dispose() {
      texture.dispose();
      material.dispose();
    },
  };
}
