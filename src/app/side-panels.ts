/**
 * The side panel with the lecture's panels and the point inspector. The app loads this module
 * with a dynamic import after the first frame is on screen: the panels (their plots, the
 * arc-length method tables, the orientation and fitting editors) and the orientation keys'
 * rotate gizmo are a separate chunk that the first picture does not wait for.
 */
import type { SceneStore } from '../sim/store';
import { createOrientationGizmo, type OrientationGizmo } from '../scene/orientation/gizmo';
import type { Viewport } from '../scene/viewport';
import type { AppContext } from '../ui/context';
import type { EditorState } from '../ui/editor-state';
import { mountArcLengthPanel } from '../ui/arc-length/panel';
import { mountFittingPanel } from '../ui/fitting/panel';
import { mountCapturePanel } from '../ui/capture/panel';
import { mountSurfacePanel } from '../ui/surface/panel';
import { mountOrientationPanel } from '../ui/orientation/panel';
import { mountSpeedPanel } from '../ui/speed/panel';
import { mountFramesPanel } from '../ui/frames/panel';
import { mountCameraPanel } from '../ui/camera/panel';
import { mountPointInspector, type InspectorActions } from '../ui/curves/point-inspector';
import { mountSceneSettings } from '../ui/scene-settings';
import { mountSidePanel, type SidePanel } from '../ui/side-panel';
import { mountKeyframesPanel } from '../ui/inbetween/panel';
import { mountScriptPanel } from '../ui/script/panel';
import { mountScriptWiring } from '../ui/script/wiring';

export interface SidePanels {
  readonly side: SidePanel;
  /** The rotate gizmo of the Orientation panel's selected key, in the 3D view. */
  readonly orientationGizmo: OrientationGizmo;
}

/** Mounts the side panel into `main` (Arc length shown first) with the inspector in its header. */
export function mountSidePanels(
  main: HTMLElement,
  context: AppContext,
  store: SceneStore,
  editor: EditorState,
  actions: InspectorActions,
  viewport: Viewport,
): SidePanels {
  const orientationGizmo = createOrientationGizmo(viewport, store);
  const side = mountSidePanel(
    main,
    { ...context, orientationGizmo },
    [
      { id: 'arc-length', label: 'Arc length', mount: mountArcLengthPanel },
      { id: 'speed', label: 'Speed', mount: mountSpeedPanel },
      { id: 'orientation', label: 'Orientation', mount: mountOrientationPanel },
      { id: 'fitting', label: 'Fitting', mount: mountFittingPanel },
      { id: 'frames', label: 'Frames', mount: mountFramesPanel },
      { id: 'cameras', label: 'Cameras', mount: mountCameraPanel },
      { id: 'capture', label: 'Capture', mount: mountCapturePanel },
      { id: 'surface', label: 'Surface', mount: mountSurfacePanel },
      { id: 'keyframes', label: 'Keyframes', mount: mountKeyframesPanel },
      { id: 'script', label: 'Script', mount: mountScriptPanel },
      { id: 'scene', label: 'Scene', mount: mountSceneSettings },
    ],
    'arc-length',
  );
  mountPointInspector(side.header, store, editor, actions);
  // The script's bars go on the timeline (the app's footer beside this column).
  mountScriptWiring(main.parentElement?.querySelector('.app__timeline') ?? null, context, editor);
  return { side, orientationGizmo };
}
