/**
 * Highlighting of the motion script for CodeMirror 6 (attached to the parser by the grammar's
 * `@external propSource`): keywords, actor and label names, numbers, strings, comments.
 */
import { styleTags, tags } from '@lezer/highlight';

export const highlighting = styleTags({
  'scene frames fps actor is object camera shape let label sequence parallel repeat times':
    tags.definitionKeyword,
  'follow curve ease accelerate until cruise decelerate smoothly turn face look along path morph wait trail orient':
    tags.keyword,
  'from to for by at with after previous every on off': tags.controlKeyword,
  'linear sine css lerp nlerp slerp squad bezier': tags.atom,
  'ActorName/Identifier': tags.className,
  'LabelName/Identifier': tags.labelName,
  'VariableName/Identifier': tags.variableName,
  'FunctionName/Identifier': tags.function(tags.variableName),
  'ShapeName/Identifier FrameName/Identifier': tags.name,
  Number: tags.number,
  String: tags.string,
  LineComment: tags.lineComment,
  '"+=" "-=" "+" "-" "*" "/" "^" "="': tags.operator,
  '"(" ")"': tags.paren,
  '"{" "}"': tags.brace,
  '"," ";"': tags.separator,
});
