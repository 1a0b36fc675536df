/**
 * Messages to the user. Errors (a broken link, a failed copy) appear as a banner with
 * role="alert" that stays until dismissed; confirmations ("Link copied") appear as a short-lived
 * status line. Text only: a message may quote a link the user pasted.
 */
import { button, element } from './dom';

export interface Notices {
  readonly element: HTMLElement;
  error(message: string): void;
  info(message: string): void;
  /** The messages of the banners now shown (for tests). */
  readonly errors: readonly string[];
  dismissAll(): void;
}

const INFO_MILLISECONDS = 3000;

export function createNotices(container: HTMLElement): Notices {
  const root = element('div', { className: 'notices' });
  const status = element('p', {
    className: 'notice notice--info',
    attributes: { role: 'status', 'aria-live': 'polite' },
  });
  status.hidden = true;
  root.append(status);
  container.append(root);
  let timer: ReturnType<typeof setTimeout> | undefined;

  const banners = (): HTMLElement[] => [...root.querySelectorAll<HTMLElement>('.notice--error')];

  return {
    element: root,
    error(message) {
      // The same message twice (two bad links in a row) is one banner.
      if (banners().some((b) => b.dataset.message === message)) return;
      const banner = element('div', {
        className: 'notice notice--error',
        attributes: { role: 'alert', 'data-message': message },
      });
      const text = element('p', { className: 'notice__text', text: message });
      const close = button('×', 'Dismiss this message', () => banner.remove(), {
        className: 'button button--icon notice__close',
      });
      banner.append(text, close);
      root.prepend(banner);
    },
    info(message) {
      status.textContent = message;
      status.hidden = false;
      clearTimeout(timer);
      timer = setTimeout(() => {
        status.hidden = true;
      }, INFO_MILLISECONDS);
    },
    get errors() {
      return banners().map((b) => b.dataset.message ?? '');
    },
    dismissAll() {
      for (const banner of banners()) banner.remove();
    },
  };
}
