// Placeholder until the fitting panel lands; replaced by its real implementation.
import type { AppContext, Panel } from '../context';

export function mountFittingPanel(container: HTMLElement, _context: AppContext): Panel {
  const heading = document.createElement('h2');
  heading.textContent = 'fitting';
  container.append(heading);
  return { dispose: () => heading.remove() };
}
