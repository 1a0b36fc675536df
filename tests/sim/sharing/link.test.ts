import { describe, expect, it } from 'vitest';
import {
  buildEmbedCode,
  buildHash,
  embedUrl,
  escapeAttribute,
  parseHash,
} from '../../../src/sim/sharing/link';

describe('parseHash', () => {
  it('reads the scene, the embed flag and the frame', () => {
    expect(parseHash('#s=AbC-_9&embed=1&frame=42')).toEqual({
      scene: 'AbC-_9',
      embed: true,
      frame: 42,
    });
  });

  it('works without the leading # and with the flags in any order', () => {
    expect(parseHash('frame=3&s=xyz')).toEqual({ scene: 'xyz', embed: false, frame: 3 });
  });

  it('gives no scene for an empty hash or one without s', () => {
    expect(parseHash('')).toEqual({ scene: null, embed: false, frame: null });
    expect(parseHash('#embed=1')).toEqual({ scene: null, embed: true, frame: null });
  });

  it('keeps an empty s as an empty scene text (the codec reports "empty")', () => {
    expect(parseHash('#s=').scene).toBe('');
  });

  it('ignores unknown parameters and bad frames', () => {
    expect(parseHash('#s=a&theme=dark&frame=-3')).toEqual({
      scene: 'a',
      embed: false,
      frame: null,
    });
    expect(parseHash('#s=a&frame=1e3').frame).toBeNull();
    expect(parseHash('#s=a&embed=0').embed).toBe(false);
  });

  it('undoes percent-encoding added by mail clients and survives malformed escapes', () => {
    expect(parseHash('#s=ab%2Dc').scene).toBe('ab-c');
    expect(parseHash('#s=ab%E0%A4%A').scene).toBe('ab%E0%A4%A');
  });
});

describe('buildHash', () => {
  it('round-trips through parseHash', () => {
    const hash = buildHash({ scene: 'Q1w-_', embed: true, frame: 7 });
    expect(hash).toBe('#s=Q1w-_&embed=1&frame=7');
    expect(parseHash(hash)).toEqual({ scene: 'Q1w-_', embed: true, frame: 7 });
  });

  it('leaves out unset flags and invalid frames', () => {
    expect(buildHash({ scene: 'a' })).toBe('#s=a');
    expect(buildHash({ scene: 'a', embed: false, frame: 2.5 })).toBe('#s=a');
  });
});

describe('embed code', () => {
  it('turns a page URL into its embed URL, keeping the scene and the frame', () => {
    expect(embedUrl('https://lab.example/#s=abc&frame=4')).toBe(
      'https://lab.example/#s=abc&embed=1&frame=4',
    );
    expect(embedUrl('https://lab.example/')).toBe('https://lab.example/#embed=1');
  });

  it('builds an iframe with escaped attributes', () => {
    const code = buildEmbedCode('https://lab.example/?a=1&b=2#s=abc', {
      title: 'Say "hi" <script>alert(1)</script>',
      width: 640,
      height: 360,
    });
    expect(code).toBe(
      '<iframe src="https://lab.example/?a=1&amp;b=2#s=abc&amp;embed=1" width="640" ' +
        'height="360" title="Say &quot;hi&quot; &lt;script&gt;alert(1)&lt;/script&gt;" ' +
        'style="border: 0" loading="lazy" allow="fullscreen; clipboard-write" ' +
        'allowfullscreen></iframe>',
    );
  });

  it('has a default size and title', () => {
    const code = buildEmbedCode('https://lab.example/#s=a', { title: '  ' });
    expect(code).toContain('width="800" height="500"');
    expect(code).toContain('title="Motion Lab scene"');
  });

  it('escapes all five HTML-special characters', () => {
    expect(escapeAttribute(`&<>"'`)).toBe('&amp;&lt;&gt;&quot;&#39;');
  });
});
