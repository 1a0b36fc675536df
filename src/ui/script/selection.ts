/**
 * Which script statement is selected (the editor's cursor line or a clicked bar): UI state shared
 * by the Script panel, the timeline's statement bars and the app (which highlights the
 * statement's actor's object in the 3D view). Not part of the scene.
 */
export interface StatementSelection {
  readonly index: number | null;
  readonly objectId: string | null;
}

let current: StatementSelection = { index: null, objectId: null };
const listeners = new Set<(selection: StatementSelection) => void>();

export const statementSelection = {
  get: (): StatementSelection => current,
  set(selection: StatementSelection): void {
    if (selection.index === current.index && selection.objectId === current.objectId) return;
    current = selection;
    for (const listener of listeners) listener(current);
  },
  subscribe(listener: (selection: StatementSelection) => void): () => void {
    listeners.add(listener);
    return () => listeners.delete(listener);
  },
};
