// The job page's live progress: server-sent events from /api/jobs/ID/events (the page's
// HttpOnly cookie carries the token; EventSource sends it on this same-origin request).
const box = document.querySelector('[data-job]');
if (box) {
  const bar = box.querySelector('progress');
  const state = box.querySelector('.state');
  const stage = box.querySelector('.stage');
  const link = box.querySelector('.model');
  const error = box.querySelector('.error');
  const events = new EventSource(`/api/jobs/${box.dataset.job}/events`);
  events.onmessage = (e) => {
    const job = JSON.parse(e.data);
    bar.value = job.progress;
    state.textContent = `${job.state} (attempt ${job.attempts} of ${job.max_attempts})`;
    stage.textContent = job.stage;
    box.dataset.state = job.state;
    if (job.error) error.textContent = job.error;
    if (job.model_id) { link.href = `/models/${job.model_id}`; link.hidden = false; }
    if (['succeeded', 'failed', 'cancelled'].includes(job.state)) events.close();
  };
}

// The catalog's upload form: the file as the request body, then a fit (bundle) or scan
// (mesh) job, then its job page. X-Physcan-Page lets the cookie authorise these POSTs.
const upload = document.querySelector('#upload');
if (upload) {
  upload.addEventListener('submit', async (e) => {
    e.preventDefault();
    const file = upload.elements.file.files[0];
    const error = document.querySelector('#upload-error');
    const bundle = file.name.toLowerCase().endsWith('.zip');
    const headers = { 'X-Physcan-Page': '1' };
    try {
      let r = await fetch(`/api/uploads?kind=${bundle ? 'bundle' : 'mesh'}&filename=${encodeURIComponent(file.name)}`,
        { method: 'POST', headers: { ...headers, 'Content-Type': 'application/octet-stream' }, body: file });
      if (!r.ok) throw new Error((await r.json()).detail);
      const up = await r.json();
      r = await fetch('/api/jobs', { method: 'POST', headers: { ...headers, 'Content-Type': 'application/json' },
        body: JSON.stringify({ kind: bundle ? 'fit' : 'scan', upload_id: up.id }) });
      if (!r.ok) throw new Error((await r.json()).detail);
      location.href = `/jobs/${(await r.json()).id}`;
    } catch (err) {
      error.textContent = String(err instanceof Error ? err.message : err);
    }
  });
}

// A card whose model cannot be drawn keeps its placeholder tile (no broken-image icon).
for (const img of document.querySelectorAll('.thumb img')) {
  const hide = () => img.classList.add('broken');
  if (img.complete && img.naturalWidth === 0) hide(); else img.addEventListener('error', hide);
}
