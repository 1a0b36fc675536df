/**
 * The editor's UI state: what is selected, whether clicks draw points, and which plane they land
 * on. It is not part of the scene (a link opens with nothing selected), so it lives here and not
 * in the store; listeners hear every change.
 */
export interface Selection {
  readonly curveId: string | null;
  readonly objectId: string | null;
  readonly pointIndex: number | null;
}

export const NO_SELECTION: Selection = { curveId: null, objectId: null, pointIndex: null };

export class EditorState {
  #selection: Selection = NO_SELECTION;
  #drawMode = false;
  #planeThroughSelected = false;
  #listeners = new Set<() => void>();

  get selection(): Selection {
    return this.#selection;
  }

  get drawMode(): boolean {
    return this.#drawMode;
  }

  /** New points land on the work plane through the selected point instead of the origin. */
  get planeThroughSelected(): boolean {
    return this.#planeThroughSelected;
  }

  select(selection: Partial<Selection>): void {
    const next = { ...this.#selection, ...selection };
    const current = this.#selection;
    if (
      next.curveId === current.curveId &&
      next.objectId === current.objectId &&
      next.pointIndex === current.pointIndex
    ) {
      return;
    }
    this.#selection = next;
    this.#emit();
  }

  setDrawMode(on: boolean): void {
    if (on === this.#drawMode) return;
    this.#drawMode = on;
    this.#emit();
  }

  setPlaneThroughSelected(on: boolean): void {
    if (on === this.#planeThroughSelected) return;
    this.#planeThroughSelected = on;
    this.#emit();
  }

  subscribe(listener: () => void): () => void {
    this.#listeners.add(listener);
    return () => this.#listeners.delete(listener);
  }

  #emit(): void {
    for (const listener of this.#listeners) listener();
  }
}
