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
