/**
 * The script's statements as bars on the timeline (two-way editing): one bar per statement that
 * runs, placed by its frames; drag a bar to move it, drag its right end to stretch it, and the
 * numbers of its line are rewritten (sim/script `rewriteStatementTiming`) and the script compiled
 * into the scene (one undo step). Clicking a bar selects its statement (the Script panel moves
 * its cursor there, the app highlights its actor). An SVG strip: the bars' places are attributes,
 * not styles.
 */
import { applyScript } from '../../sim/script/apply';
import { rewriteStatementTiming } from '../../sim/script';
import type { AppContext, Panel } from '../context';
import { element } from '../dom';
import { draggedSpan, statementBars, type StatementBar } from './bars-model';
import { statementSelection } from './selection';

const SVG = 'http://www.w3.org/2000/svg';
const WIDTH = 1000;
const EDGE_PIXELS = 8;

export function mountStatementBars(container: HTMLElement, context: AppContext): Panel {
  const { store } = context;
  const root = element('div', {
    className: 'statement-bars',
    attributes: { 'aria-label': 'Script statements on the timeline', role: 'group' },
  });
  const svg = document.createElementNS(SVG, 'svg');
  svg.setAttribute('viewBox', `0 0 ${WIDTH} 20`);
  svg.setAttribute('preserveAspectRatio', 'none');
  svg.setAttribute('width', '100%');
  svg.setAttribute('height', '100%');
  root.append(svg);
  container.append(root);
  let bars: StatementBar[] = [];

  const render = (): void => {
    const source = store.scene.script?.source ?? '';
    bars = source === '' ? [] : statementBars(source, store.scene.timeline.frames);
    root.hidden = bars.length === 0;
    const selected = statementSelection.get().index;
    svg.replaceChildren(
      ...bars.map((bar) => {
        const rect = document.createElementNS(SVG, 'rect');
        rect.setAttribute('x', String(bar.left * WIDTH));
        rect.setAttribute('y', '2');
        rect.setAttribute('width', String(Math.max(bar.width * WIDTH, 4)));
        rect.setAttribute('height', '16');
        rect.setAttribute('rx', '3');
        rect.setAttribute(
          'class',
          bar.index === selected ? 'statement-bar statement-bar--selected' : 'statement-bar',
        );
        rect.setAttribute('data-statement', String(bar.index));
        rect.setAttribute(
          'aria-label',
          `line ${bar.line}: ${bar.label}, frames ${bar.start} to ${bar.end}`,
        );
        const title = document.createElementNS(SVG, 'title');
        title.textContent = `line ${bar.line}: ${bar.label} (frames ${bar.start}–${bar.end})`;
        rect.append(title);
        attachDrag(rect, bar);
        return rect;
      }),
    );
  };

  const attachDrag = (rect: SVGRectElement, bar: StatementBar): void => {
    rect.addEventListener('pointerdown', (event) => {
      const box = rect.getBoundingClientRect();
      const how =
        box.right - event.clientX <= EDGE_PIXELS && bar.end > bar.start ? 'stretch' : 'move';
      const startX = event.clientX;
      const total = Math.max(store.scene.timeline.frames, 1);
      const framesPerPixel = total / svg.getBoundingClientRect().width;
      rect.setPointerCapture(event.pointerId);
      statementSelection.set({ index: bar.index, objectId: null });
      let span = { start: bar.start, end: bar.end };
      const move = (e: PointerEvent): void => {
        span = draggedSpan(bar, (e.clientX - startX) * framesPerPixel, how, total);
        rect.setAttribute('x', String((span.start / total) * WIDTH));
        rect.setAttribute('width', String(Math.max(((span.end - span.start) / total) * WIDTH, 4)));
      };
      const up = (): void => {
        rect.removeEventListener('pointermove', move);
        rect.removeEventListener('pointerup', up);
        rect.removeEventListener('pointercancel', up);
        if (span.start === bar.start && span.end === bar.end) return render();
        commitSpan(context, bar.index, span.start, span.end);
      };
      rect.addEventListener('pointermove', move);
      rect.addEventListener('pointerup', up);
      rect.addEventListener('pointercancel', up);
      event.preventDefault();
    });
  };

  render();
  const unsubscribe = store.subscribe((scene, previous) => {
    if (scene.script !== previous.script || scene.timeline.frames !== previous.timeline.frames)
      render();
  });
  // A selection changes classes only: rebuilding would drop the bar being dragged.
  const unselect = statementSelection.subscribe((selection) => {
    for (const rect of svg.querySelectorAll('rect')) {
      const selected = rect.getAttribute('data-statement') === String(selection.index);
      rect.setAttribute(
        'class',
        selected ? 'statement-bar statement-bar--selected' : 'statement-bar',
      );
    }
  });
  return {
    dispose() {
      unsubscribe();
      unselect();
      root.remove();
    },
  };
}

/** Rewrite statement `index` to [start, end] and commit the compiled script (or say why not). */
export function commitSpan(
  context: AppContext,
  index: number,
  start: number,
  end: number,
): boolean {
  const { store } = context;
  const source = store.scene.script?.source ?? '';
  const rewritten = rewriteStatementTiming(source, index, start, end);
  if (!rewritten.ok) {
    context.notify(`The bar could not be moved: ${rewritten.reason}`, 'error');
    return false;
  }
  const applied = applyScript(store.scene, rewritten.source);
  if (!applied.ok) {
    context.notify(
      applied.diagnostics[0]?.message ?? 'The script does not compile there.',
      'error',
    );
    return false;
  }
  const result = store.commit(applied.scene);
  if (!result.ok) context.notify(result.message, 'error');
  return result.ok;
}
