/**
 * Children of a syntax node by name, read by walking its child list once. Lezer's
 * `getChild`/`getChildren` build a TreeCursor per call; the compiler asks a few names of every
 * node, so the walk is what it needs. Same children as those (the grammar has no anonymous
 * nodes and no node groups).
 */
import type { SyntaxNode } from '@lezer/common';

/** The first child named `name`, or null. */
export function childNamed(node: SyntaxNode, name: string): SyntaxNode | null {
  for (let child = node.firstChild; child; child = child.nextSibling) {
    if (child.name === name) return child;
  }
  return null;
}

/** Every child named `name`, in order. */
export function childrenNamed(node: SyntaxNode, name: string): SyntaxNode[] {
  const out: SyntaxNode[] = [];
  for (let child = node.firstChild; child; child = child.nextSibling) {
    if (child.name === name) out.push(child);
  }
  return out;
}
