// The side panel's tabs: only the visible tab's panel is mounted (hidden panels cost nothing while
// the user drags), tabs follow the WAI-ARIA pattern, and a failing panel shows a message in place.
import { afterEach, describe, expect, it } from 'vitest';
import { defaultScene } from '../../../src/sim/default-scene';
import { SceneStore } from '../../../src/sim/store';
import type { AppContext } from '../../../src/ui/context';
import { mountSidePanel, type TabDefinition } from '../../../src/ui/side-panel';

afterEach(() => document.body.replaceChildren());

const context: AppContext = {
  store: new SceneStore(defaultScene()),
  getFrame: () => 0,
  setFrame: () => undefined,
  onFrame: () => () => undefined,
  getSelection: () => ({ curveId: null, objectId: null, pointIndex: null }),
  onSelection: () => () => undefined,
  notify: () => undefined,
};

function tabs(log: string[]): TabDefinition[] {
  const tab = (id: string): TabDefinition => ({
    id,
    label: id.toUpperCase(),
    mount(container) {
      log.push(`mount ${id}`);
      container.append(Object.assign(document.createElement('p'), { textContent: `${id} body` }));
      return { dispose: () => log.push(`dispose ${id}`) };
    },
  });
  return [
    tab('a'),
    tab('b'),
    {
      id: 'broken',
      label: 'Broken',
      mount: () => {
        throw new Error('no data');
      },
    },
  ];
}

describe('side panel', () => {
  it('mounts only the visible tab and disposes it when another is shown', () => {
    const log: string[] = [];
    const side = mountSidePanel(document.body, context, tabs(log), 'a');
    expect(log).toEqual(['mount a']);
    expect(side.element.textContent).toContain('a body');
    (document.querySelector('[data-tab="b"]') as HTMLButtonElement).click();
    expect(log).toEqual(['mount a', 'dispose a', 'mount b']);
    expect(side.activeTab).toBe('b');
    expect(side.element.textContent).not.toContain('a body');
    expect(document.querySelector('[data-tab="b"]')!.getAttribute('aria-selected')).toBe('true');
    expect(document.querySelector('[data-tab="a"]')!.getAttribute('aria-selected')).toBe('false');
  });

  it('moves between tabs with the arrow keys, wrapping around', () => {
    const log: string[] = [];
    const side = mountSidePanel(document.body, context, tabs(log), 'a');
    const first = document.querySelector('[data-tab="a"]') as HTMLButtonElement;
    first.dispatchEvent(new KeyboardEvent('keydown', { key: 'ArrowLeft', bubbles: true }));
    expect(side.activeTab).toBe('broken');
    expect(document.activeElement).toBe(document.querySelector('[data-tab="broken"]'));
  });

  it('shows a message in place of a panel that fails to mount, and the others still work', () => {
    const log: string[] = [];
    const side = mountSidePanel(document.body, context, tabs(log), 'broken');
    expect(side.element.textContent).toContain(
      'The Broken panel could not be shown: Error: no data',
    );
    side.show('a');
    expect(side.element.textContent).toContain('a body');
  });
});
