// Entry point: mount the Motion Lab app shell into #app and expose it for tests and the benchmark.
import './styles/app.css';
import { startApp, type MotionLabHandle } from './app/app';

declare global {
  interface Window {
    __motionLab?: MotionLabHandle;
  }
}

const root = document.querySelector<HTMLDivElement>('#app');
if (root) {
  startApp(root)
    .then((app) => {
      window.__motionLab = app;
    })
    .catch((error: unknown) => {
      // The last resort: say what happened instead of leaving a blank page.
      root.textContent = `Motion Lab could not start: ${String(error)}`;
      console.error(error);
    });
}
