/**
 * Paints a Keyframes picture (model.ts) on a 2D canvas: onion skins faint, keys in the key colour
 * (the one being edited thicker, with its point handles), the inbetween of the frame, moving
 * points' paths dashed with their via handles, and a red ring where the inbetween crosses itself.
 */
import type { Point2 } from '../../core/inbetween';
import type { KeyframesPicture, PlaneTransform, Stroke } from './model';

const COLORS: Record<Stroke['role'], string> = {
  key: '#2e86ab',
  'active-key': '#2e86ab',
  onion: '#8a8f98',
  inbetween: '#e4572e',
  'moving-path': '#76b041',
};

function trace(
  context: CanvasRenderingContext2D,
  points: readonly Point2[],
  closed: boolean,
  transform: PlaneTransform,
): void {
  context.beginPath();
  points.forEach((p, i) => {
    const [x, y] = transform.toCanvas(p);
    if (i === 0) context.moveTo(x, y);
    else context.lineTo(x, y);
  });
  if (closed) context.closePath();
}

function dot(
  context: CanvasRenderingContext2D,
  p: Point2,
  radius: number,
  transform: PlaneTransform,
): void {
  const [x, y] = transform.toCanvas(p);
  context.beginPath();
  context.arc(x, y, radius, 0, 2 * Math.PI);
}

export function paintPicture(
  context: CanvasRenderingContext2D,
  picture: KeyframesPicture,
  transform: PlaneTransform,
): void {
  context.clearRect(0, 0, transform.size, transform.size);
  context.lineJoin = 'round';
  for (const stroke of picture.strokes) {
    context.globalAlpha = stroke.alpha;
    context.strokeStyle = COLORS[stroke.role];
    context.lineWidth = stroke.role === 'active-key' || stroke.role === 'inbetween' ? 2.5 : 1.25;
    context.setLineDash(stroke.role === 'moving-path' ? [5, 4] : []);
    if (stroke.points.length === 1) {
      dot(context, stroke.points[0]!, 3, transform);
      context.stroke();
    } else {
      trace(context, stroke.points, stroke.closed, transform);
      context.stroke();
    }
  }
  context.globalAlpha = 1;
  context.setLineDash([]);
  context.fillStyle = COLORS['active-key'];
  for (const p of picture.handles) {
    dot(context, p, 4, transform);
    context.fill();
  }
  context.fillStyle = COLORS['moving-path'];
  for (const h of picture.viaHandles) {
    dot(context, h.point, 5, transform);
    context.fill();
  }
  for (const p of picture.movingDots) {
    dot(context, p, 3.5, transform);
    context.fill();
  }
  context.strokeStyle = '#d00000';
  context.lineWidth = 2;
  for (const c of picture.crossings) {
    dot(context, c.point, 7, transform);
    context.stroke();
  }
}
