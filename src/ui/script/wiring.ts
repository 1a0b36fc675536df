/**
 * The script's place in the app besides its panel: the statement bars on the timeline, the
 * selected statement's actor selected in the 3D view, and the watch that says which statement
 * owns what a hand edit changed (sim/script `scriptOwners`): a drag of a key or a change of an
 * ease that differs from what the script makes gets a notice naming the statement's line, never
 * a silent conflict. Mounted with the side panels (after the first frame).
 */
import { scriptOwners } from '../../sim/script/apply';
import type { AppContext, Panel } from '../context';
import type { EditorState } from '../editor-state';
import { statementSelection } from './selection';
import { mountStatementBars } from './statement-bars';

/** Pause after a hand edit before the script is compiled to compare (a drag makes many). */
const OWNERSHIP_DELAY = 300;

export function mountScriptWiring(
  timeline: HTMLElement | null,
  context: AppContext,
  editor: EditorState,
): Panel {
  const bars = timeline === null ? null : mountStatementBars(timeline, context);
  const unselect = statementSelection.subscribe((selection) => {
    if (selection.objectId !== null) editor.select({ objectId: selection.objectId });
  });
  let timer: ReturnType<typeof setTimeout> | undefined;
  let said = '';
  const unsubscribe = context.store.subscribe((scene, previous) => {
    if (!scene.script || scene.script !== previous.script || scene.objects === previous.objects) {
      if (scene.script !== previous.script) said = '';
      if (!scene.script || scene.objects === previous.objects) return;
      if (scene.script !== previous.script) return;
    }
    clearTimeout(timer);
    timer = setTimeout(() => {
      const owners = scriptOwners(context.store.scene);
      const message = owners.map((o) => o.message).join(' ');
      if (message !== '' && message !== said) context.notify(message);
      said = message;
    }, OWNERSHIP_DELAY);
  });
  return {
    dispose() {
      clearTimeout(timer);
      bars?.dispose();
      unselect();
      unsubscribe();
    },
  };
}
