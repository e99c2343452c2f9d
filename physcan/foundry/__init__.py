"""The model foundry (issue 16, paper §1): a multi-user service that turns uploaded scan
bundles, meshes and virtual scan orders into behavior models.

``physcan foundry serve --data DIR`` runs an HTTP JSON API (OpenAPI at ``/openapi.json``),
server-rendered web pages and N worker processes over one database: SQLite in DIR by
default (nothing to install), PostgreSQL with ``--database postgresql://…``. Modules:

- ``db``: the SQLAlchemy 2 tables and the engine (SQLite WAL, or psycopg 3);
  ``migrations/``: their Alembic migrations, run by ``migrate`` on every start;
- ``blobs``: the content-addressed (sha256) file store under DIR;
- ``users``: users and API tokens (stored hashed), quotas, the audit log;
- ``queue``: the durable job queue on the database (claim, lease, heartbeat, retry, cancel);
- ``runner`` / ``worker``: what a job does (the same API as ``physcan fit`` / ``scan``) and
  the worker process that claims and runs jobs;
- ``api`` / ``pages``: the HTTP API and the web pages; ``server``: ``serve``;
- ``client``: ``FoundryClient``, the Python client the ``physcan foundry`` commands use.

See docs/foundry.md.
"""
