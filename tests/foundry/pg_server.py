"""A throw-away PostgreSQL server for the foundry tests: Debian's server binaries
(``/usr/lib/postgresql/*/bin``, from ``make postgresql``), a cluster made by ``initdb`` in a
temporary directory, listening on a unix socket there only (no TCP port). ``initdb`` refuses
to run as root, so as root both it and the server run as the ``postgres`` user the Debian
package creates (``runuser -u postgres --``)."""
from __future__ import annotations

import glob
import os
import pwd
import signal
import shutil
import subprocess
import tempfile
import time
import uuid


def postgres_bin() -> str | None:
    """The newest Debian PostgreSQL bin directory with initdb, or None."""
    found = sorted(glob.glob("/usr/lib/postgresql/*/bin/initdb"), key=lambda p: int(p.split("/")[4]))
    return os.path.dirname(found[-1]) if found else None


class PostgresServer:
    """``start()`` a cluster; ``new_database()`` → a URL; ``stop()`` removes everything."""

    PORT = 5433

    def __init__(self, bindir: str):
        self.bindir = bindir
        self.root = tempfile.mkdtemp(prefix="physcan-pg-")
        self.data = os.path.join(self.root, "data")
        self.proc = None
        self.as_user: list[str] = []
        if os.geteuid() == 0:
            pw = pwd.getpwnam("postgres")
            os.chown(self.root, pw.pw_uid, pw.pw_gid)
            self.as_user = ["runuser", "-u", "postgres", "--"]

    def start(self) -> "PostgresServer":
        subprocess.run(self.as_user + [f"{self.bindir}/initdb", "-D", self.data, "-A", "trust", "-U", "postgres",
                                       "--no-sync", "-E", "UTF8"], check=True, capture_output=True)
        self.proc = subprocess.Popen(
            self.as_user + [f"{self.bindir}/postgres", "-D", self.data, "-k", self.root, "-p", str(self.PORT),
                            "-c", "listen_addresses=", "-c", "fsync=off", "-c", "max_connections=200"],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        deadline = time.monotonic() + 30
        while subprocess.run([f"{self.bindir}/pg_isready", "-h", self.root, "-p", str(self.PORT)],
                             capture_output=True).returncode != 0:
            if self.proc.poll() is not None or time.monotonic() > deadline:
                raise RuntimeError(f"PostgreSQL did not start in {self.data}")
            time.sleep(0.1)
        return self

    def url(self, db: str) -> str:
        return f"postgresql://postgres@/{db}?host={self.root}&port={self.PORT}"

    def new_database(self) -> str:
        import psycopg
        name = f"foundry_{uuid.uuid4().hex[:12]}"
        with psycopg.connect(host=self.root, port=self.PORT, user="postgres", dbname="postgres",
                             autocommit=True) as conn:
            conn.execute(f'CREATE DATABASE "{name}"')
        return self.url(name)

    def stop(self) -> None:
        if self.proc is not None and self.proc.poll() is None:
            try:    # SIGINT to the postmaster itself (runuser passes on only SIGTERM): "fast" shutdown
                with open(os.path.join(self.data, "postmaster.pid")) as f:
                    os.kill(int(f.readline()), signal.SIGINT)
            except (OSError, ValueError):
                self.proc.terminate()
            try:
                self.proc.wait(10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        shutil.rmtree(self.root, ignore_errors=True)
