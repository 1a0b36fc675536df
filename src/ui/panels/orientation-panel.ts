// Placeholder until the orientation panel lands; replaced by its real implementation.
import type { AppContext, Panel } from '../context';

export function mountOrientationPanel(container: HTMLElement, _context: AppContext): Panel {
  const heading = document.createElement('h2');
  heading.textContent = 'orientation';
  container.append(heading);
  return { dispose: () => heading.remove() };
}
