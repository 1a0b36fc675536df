// Placeholder until the arc-length panel lands; replaced by its real implementation.
import type { AppContext, Panel } from '../context';

export function mountArcLengthPanel(container: HTMLElement, _context: AppContext): Panel {
  const heading = document.createElement('h2');
  heading.textContent = 'arc-length';
  container.append(heading);
  return { dispose: () => heading.remove() };
}
