/**
 * The side panel: the point inspector on top, then tabs for the lecture's panels (Arc length,
 * Speed, Orientation, Fitting) and the scene settings. Tabs follow the WAI-ARIA tabs pattern
 * (arrow keys move between tabs). Only the visible tab's panel is mounted, so a hidden panel
 * costs nothing while the user drags a point.
 */
import type { AppContext, Panel } from './context';
import { element } from './dom';

export interface TabDefinition {
  readonly id: string;
  readonly label: string;
  readonly mount: (container: HTMLElement, context: AppContext) => Panel;
}

export interface SidePanel extends Panel {
  readonly element: HTMLElement;
  /** Where the point inspector goes (above the tabs). */
  readonly header: HTMLElement;
  show(tabId: string): void;
  readonly activeTab: string;
}

export function mountSidePanel(
  container: HTMLElement,
  context: AppContext,
  tabs: readonly TabDefinition[],
  initialTab: string,
): SidePanel {
  const root = element('aside', {
    className: 'side',
    attributes: { 'aria-label': 'Panels', id: 'side-panel' },
  });
  const header = element('div', { className: 'side__header' });
  const tablist = element('div', {
    className: 'tabs',
    attributes: { role: 'tablist', 'aria-label': 'Panels' },
  });
  const body = element('div', {
    className: 'side__body',
    attributes: { role: 'tabpanel', tabindex: '0' },
  });
  root.append(header, tablist, body);
  container.append(root);

  const buttons = tabs.map((tab) => {
    const node = element('button', {
      className: 'tab',
      text: tab.label,
      attributes: {
        type: 'button',
        role: 'tab',
        id: `tab-${tab.id}`,
        'aria-controls': 'side-panel-body',
        'data-tab': tab.id,
      },
    });
    node.addEventListener('click', () => show(tab.id));
    node.addEventListener('keydown', (event) => {
      const index = tabs.indexOf(tab);
      const move = event.key === 'ArrowRight' ? 1 : event.key === 'ArrowLeft' ? -1 : 0;
      if (move === 0) return;
      event.preventDefault();
      const next = tabs[(index + move + tabs.length) % tabs.length]!;
      show(next.id);
      buttonsById.get(next.id)?.focus();
    });
    tablist.append(node);
    return [tab.id, node] as const;
  });
  const buttonsById = new Map(buttons);
  body.id = 'side-panel-body';

  let active = '';
  let mounted: Panel | null = null;
  function show(tabId: string): void {
    const tab = tabs.find((t) => t.id === tabId) ?? tabs[0];
    if (tab === undefined || tab.id === active) return;
    mounted?.dispose();
    body.replaceChildren();
    active = tab.id;
    for (const [id, node] of buttonsById) {
      node.setAttribute('aria-selected', String(id === active));
      node.tabIndex = id === active ? 0 : -1;
    }
    body.setAttribute('aria-labelledby', `tab-${tab.id}`);
    const content = element('div', { className: `panel panel--${tab.id}` });
    body.append(content);
    try {
      mounted = tab.mount(content, context);
    } catch (error) {
      // A panel that fails must not take the editor down with it: say so where it would be.
      mounted = null;
      content.textContent = `The ${tab.label} panel could not be shown: ${String(error)}`;
      console.error(error);
    }
  }
  show(initialTab);

  return {
    element: root,
    header,
    show,
    get activeTab() {
      return active;
    },
    dispose() {
      mounted?.dispose();
      root.remove();
    },
  };
}
