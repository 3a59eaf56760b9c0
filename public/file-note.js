// A classic script (browsers run these from file://, not modules): opened from disk, the page shows its
// note on how to serve it, and KaTeX's MathML alone (its stylesheet, which hides the copy, cannot load).
if (location.protocol === 'file:') {
  var note = document.getElementById('file-note');
  if (note) note.hidden = false;
  var style = document.createElement('style');
  style.textContent = '.katex-html { display: none; }';
  document.head.append(style);
}
