// Entry point; the app shell is mounted here.
const root = document.querySelector<HTMLDivElement>('#app');
if (root) root.textContent = 'Motion Lab';
