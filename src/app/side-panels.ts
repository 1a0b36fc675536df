/**
 * The side panel with the lecture's panels and the point inspector. The app loads this module
 * with a dynamic import after the first frame is on screen: the panels (their plots, the
 * arc-length method tables, the orientation and fitting editors) are a separate chunk that the
 * first picture does not wait for.
 */
import type { SceneStore } from '../sim/store';
import type { AppContext } from '../ui/context';
import type { EditorState } from '../ui/editor-state';
import { mountArcLengthPanel } from '../ui/panels/arc-length-panel';
import { mountFittingPanel } from '../ui/panels/fitting-panel';
import { mountOrientationPanel } from '../ui/panels/orientation-panel';
import { mountSpeedPanel } from '../ui/panels/speed-panel';
import { mountPointInspector, type InspectorActions } from '../ui/point-inspector';
import { mountSceneSettings } from '../ui/scene-settings';
import { mountSidePanel, type SidePanel } from '../ui/side-panel';

/** Mounts the side panel into `main` (Arc length shown first) with the inspector in its header. */
export function mountSidePanels(
  main: HTMLElement,
  context: AppContext,
  store: SceneStore,
  editor: EditorState,
  actions: InspectorActions,
): SidePanel {
  const side = mountSidePanel(
    main,
    context,
    [
      { id: 'arc-length', label: 'Arc length', mount: mountArcLengthPanel },
      { id: 'speed', label: 'Speed', mount: mountSpeedPanel },
      { id: 'orientation', label: 'Orientation', mount: mountOrientationPanel },
      { id: 'fitting', label: 'Fitting', mount: mountFittingPanel },
      { id: 'scene', label: 'Scene', mount: mountSceneSettings },
    ],
    'arc-length',
  );
  mountPointInspector(side.header, store, editor, actions);
  return side;
}
