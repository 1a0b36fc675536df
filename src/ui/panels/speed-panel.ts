// Placeholder until the speed panel lands; replaced by its real implementation.
import type { AppContext, Panel } from '../context';

export function mountSpeedPanel(container: HTMLElement, _context: AppContext): Panel {
  const heading = document.createElement('h2');
  heading.textContent = 'speed';
  container.append(heading);
  return { dispose: () => heading.remove() };
}
