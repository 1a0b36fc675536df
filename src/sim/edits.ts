/**
 * Changes to the scene as a whole (the work plane, the timeline, the view, the title and notes),
 * as pure functions Scene → Scene. Like the topic edits (curves/edits.ts, speed/edits.ts, …) each
 * returns a new value sharing what did not change, or the same scene when nothing changes, which
 * the store ignores.
 */
import type { Scene, WorkPlane } from './scene';

export const setWorkPlane = (scene: Scene, workPlane: WorkPlane): Scene =>
  scene.view.workPlane === workPlane ? scene : { ...scene, view: { ...scene.view, workPlane } };

export const setTimeline = (scene: Scene, change: Partial<Scene['timeline']>): Scene => {
  const timeline = { ...scene.timeline, ...change };
  const same = (Object.keys(change) as (keyof Scene['timeline'])[]).every(
    (key) => scene.timeline[key] === timeline[key],
  );
  return same ? scene : { ...scene, timeline };
};

export const setView = (scene: Scene, change: Partial<Scene['view']>): Scene => {
  const same = (Object.keys(change) as (keyof Scene['view'])[]).every(
    (key) => scene.view[key] === change[key],
  );
  return same ? scene : { ...scene, view: { ...scene.view, ...change } };
};

export const setBeads = (scene: Scene, change: Partial<Scene['view']['beads']>): Scene => {
  const beads = { ...scene.view.beads, ...change };
  const same = (Object.keys(change) as (keyof Scene['view']['beads'])[]).every(
    (key) => scene.view.beads[key] === beads[key],
  );
  return same ? scene : { ...scene, view: { ...scene.view, beads } };
};

export const setText = (scene: Scene, change: { title?: string; notes?: string }): Scene => {
  const title = change.title ?? scene.title;
  const notes = change.notes ?? scene.notes;
  return title === scene.title && notes === scene.notes ? scene : { ...scene, title, notes };
};
