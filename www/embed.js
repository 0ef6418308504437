// The example page's one script: a button that removes the second figure,
// which frees its GPU device and listeners (the element's
// disconnectedCallback calls destroy()).
document.getElementById('remove-second').addEventListener('click', (event) => {
  document.getElementById('second')?.remove();
  /** @type {HTMLButtonElement} */ (event.target).disabled = true;
});
