"""The ``physcan`` command: a thin layer over the Python API (typer + rich).

Every subcommand has ``--help``; long work shows progress bars; ``--json`` prints one
JSON object for scripts. Bad input exits with status 2 and a message naming the file,
field, value and what is allowed.
"""
from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Optional

import typer

from .errors import PhyscanError

app = typer.Typer(add_completion=False, no_args_is_help=True,
                  help="Scan the physical interaction behavior of 3-D objects into one .glb behavior model.")
bundle_app = typer.Typer(no_args_is_help=True, help="Work with scan bundles (the measurement format).")
app.add_typer(bundle_app, name="bundle")


#: What a command reports as the user's mistake (exit 2, the message alone, no traceback): bad
#: input (PhyscanError, ValueError) and files that cannot be read or written (OSError, with
#: FileExistsError and PermissionError among them). Anything else is a bug and shows its traceback.
USER_ERRORS = (PhyscanError, ValueError, OSError)


def _fail(err: Exception) -> None:
    if isinstance(err, OSError) and err.filename and err.strerror:   # FileExistsError, EACCES, ...
        err = f"{err.filename}: {err.strerror}"
    typer.secho(f"error: {err}", fg=typer.colors.RED, err=True)
    raise typer.Exit(code=2)


def _print_json(obj) -> None:
    typer.echo(json.dumps(obj, indent=2, sort_keys=True, default=float))


def _modalities(only: Optional[str]):
    from .modalities import MODALITIES
    if only is None:
        return None
    chosen = tuple(m.strip().replace("-", "_") for m in only.split(",") if m.strip())
    bad = [m for m in chosen if m not in MODALITIES]
    if bad:
        raise PhyscanError(f"--only: {bad} unknown; allowed: {', '.join(MODALITIES)}")
    return chosen


@app.command()
def scan(obj: str = typer.Argument(..., metavar="OBJECT", help="tiger, pot, block, or a mesh file (PLY/OBJ/STL/OFF/glTF; repaired and decimated as needed)"),
         out: Path = typer.Option(..., "--out", help="output directory for OBJECT.glb and OBJECT.bundle/"),
         seed: int = typer.Option(0, "--seed", help="seed of every random process (same seed, same bytes)"),
         material: Optional[str] = typer.Option(None, "--material", help="material name for a user mesh (e.g. plastic, wood, steel)"),
         young: Optional[float] = typer.Option(None, "--young", help="Young's modulus in Pa (overrides the material)"),
         poisson: Optional[float] = typer.Option(None, "--poisson", help="Poisson ratio (overrides the material)"),
         density: Optional[float] = typer.Option(None, "--density", help="density in kg/m³ (overrides the material)"),
         only: Optional[str] = typer.Option(None, "--only", help="comma-separated modalities: deformation,contact_texture,sound (default: tiger deformation+texture, pot texture+sound, others all)"),
         levels: int = typer.Option(2, "--levels", min=1, max=4, help="subdivision levels above the base mesh"),
         base_vertices: int = typer.Option(150, "--base-vertices", min=20, help="vertices of the base (level-0) mesh"),
         geometry: Optional[str] = typer.Option(None, "--geometry",
                                                help="simplified-truth or reconstructed (range scans + colour images → Poisson, paper §4); default: reconstructed for the tiger and the pot, simplified-truth for a user mesh"),
         texture: bool = typer.Option(True, "--texture/--no-texture", help="pack the texture atlas from the colour images (reconstructed geometry)"),
         units: Optional[str] = typer.Option(None, "--units", help="length unit of a mesh file: mm, cm, m or in (files carry none)"),
         size: Optional[str] = typer.Option(None, "--size", help="scale a mesh file to this longest side, e.g. 15cm, 0.2m, 6in"),
         allow_partial: bool = typer.Option(False, "--allow-partial", help="exit 0 even when a modality came out partial, unusable or degenerate"),
         as_json: bool = typer.Option(False, "--json", help="print a JSON summary instead of progress bars")):
    """Plan, acquire on the virtual facility, estimate, and write OBJECT.glb plus its scan bundle.

    A mesh file is repaired (holes, stray sheets, duplicates, orientation; the changes and
    the Hausdorff distance are printed and kept in the model's provenance), checked for a
    plausible size (give --units or --size), and decimated to the facility's resolution
    (~3,000 surface vertices, ~9,000 FEM nodes) whatever its triangle count. Budget: up to
    1 M triangles in ≤ 5 min and ≤ 4 GB on 2 cores (benchmarks/user_meshes). Without a
    terminal, progress is one line per stage.

    Exit status: 0 a whole model; 2 bad input (nothing written); 3 written, but a modality
    came out partial, unusable or degenerate (a Green's function of zeros, no modes in band;
    each named with its reason and what to change), unless --allow-partial.
    """
    from .facility.objects.registry import get_object
    from .modelfile.summary import format_summary, summarize_model
    from .facility.objects.user_mesh import mesh_options
    from .progress import stage_progress
    from .scan import scan_object
    try:
        params = {k: v for k, v in (("young", young), ("poisson", poisson), ("density", density)) if v is not None}
        modalities = _modalities(only)
        with stage_progress(enabled=not as_json) as stage:
            target = get_object(obj, material=material, **params, **mesh_options(obj, units, size, stage))
            result = scan_object(target, out, seed=seed, modalities=modalities, levels=levels,
                                 base_vertices=base_vertices, geometry=geometry, texture=texture,
                                 stage=stage, display_mesh=obj if target.preparation else None)
    except USER_ERRORS as err:
        _fail(err)
    from .facility.outcome import degenerate_modalities, merge_into_status
    from .fit_status import fit_status, format_status
    summary = summarize_model(result.model)
    status = merge_into_status(fit_status(result.model),
                               {**degenerate_modalities(result.model, target), **(result.failed or {})})
    if as_json:
        _print_json({"model": str(result.model_path), "bundle": str(result.bundle_path),
                     "seconds": result.seconds, "summary": summary, "fit_status": status,
                     "preparation": target.preparation})
    else:
        typer.echo(format_summary(summary) + f"\n{format_status(status)}")
        if target.preparation:
            typer.echo(target.preparation["repair_summary"])
        typer.echo(f"\nwrote {result.model_path} and {Path(out) / result.bundle_path.name}/ "
                   f"(acquire {result.seconds['acquire']} s, fit {result.seconds['fit']} s)")
    if status["degraded"] and not allow_partial:
        raise typer.Exit(code=status["exit_code"])


@app.command()
def fit(bundle: Path = typer.Argument(..., help="scan bundle directory or .zip"),
        out: Path = typer.Option(..., "--out", help="the behavior model to write (.glb)"),
        texture: bool = typer.Option(True, "--texture/--no-texture", help="pack the texture atlas when the bundle has colour images"),
        as_json: bool = typer.Option(False, "--json", help="print the model summary as JSON"),
        allow_partial: bool = typer.Option(False, "--allow-partial", help="exit 0 even when a modality came out partial or unusable"),
        max_modes: int = typer.Option(100, "--max-modes", min=0, help="sound: keep at most N modes, those that matter most for resynthesis (0: every mode above the noise)"),
        residual: bool = typer.Option(True, "--residual/--no-residual", help="sound: also store the residual (noise) model of what the modes leave out of each recording (format 1.5)"),
        display_mesh: Optional[Path] = typer.Option(None, "--display-mesh", help="the mesh file a user-mesh bundle was scanned from: its detail and look become the model's display surface (as physcan scan does)")):
    """Estimate a behavior model from any scan bundle (virtual or a real rig's).

    Exit status: 0 a whole model; 2 bad input (nothing written); 3 the model was written but
    a modality came out partial or unusable (rubs rejected, columns rank-deficient, pings
    refused; each named with its reason), unless --allow-partial."""
    from .bundle import bundle_hash, read_bundle
    from .modelfile import write_model
    from .modelfile.summary import format_summary, summarize_model
    from .progress import rich_progress
    from .scan import fit_bundle
    if out.suffix.lower() != ".glb":
        _fail(PhyscanError(f"--out {out}: the model file must end in .glb"))
    from .outdir import claim_output
    try:
        with claim_output(out):    # writable and ours before the fit (physcan.outdir)
            records = read_bundle(bundle)
            with rich_progress(enabled=not as_json) as stage:
                model = fit_bundle(records, stage=stage, texture=texture,
                                   bundle_id={"name": Path(bundle).name, "sha256": bundle_hash(bundle)},
                                   fit_options={"sound": {"max_modes": max_modes or None, "residual": residual}})
                if display_mesh is not None:   # scale and offset as the scan prepared the mesh
                    from .geometry.appearance import attach_display
                    model = attach_display(model, display_mesh, model.provenance.get("preparation", {}), stage=stage)
            from .modelfile.greens import PRODUCT_ENCODING
            write_model(model, out, u_encoding=PRODUCT_ENCODING)   # int8 + near field (docs/format.md)
    except USER_ERRORS as err:
        _fail(err)
    from .fit_status import fit_status, format_status
    summary, status = summarize_model(model), fit_status(model, records)
    _print_json({**summary, "fit_status": status}) if as_json else typer.echo(
        format_summary(summary) + f"\n{format_status(status)}\nwrote {out}")
    if status["degraded"] and not allow_partial:
        raise typer.Exit(code=status["exit_code"])


@app.command()
def info(model: Path = typer.Argument(..., help="behavior model (.glb)"),
         as_json: bool = typer.Option(False, "--json", help="one JSON object: levels, geometry_source, deformation, contact_texture, sound, ...")):
    """Describe a behavior model: levels, behaviors present, key figures, residuals, provenance."""
    from .modelfile import read_model
    from .modelfile.summary import format_summary, summarize_model
    try:
        summary = summarize_model(read_model(model))
    except USER_ERRORS as err:
        _fail(err)
    _print_json(summary) if as_json else typer.echo(format_summary(summary))


@bundle_app.command("validate")
def bundle_validate(bundle: Path = typer.Argument(..., help="scan bundle directory or .zip"),
                    as_json: bool = typer.Option(False, "--json", help="print the summary as JSON")):
    """Check a scan bundle: its schema, every file it names, and every fit's preconditions (the
    same checks fit runs). Prints each finding (error: fit would fail or mis-fit; warning:
    lower quality); exit 2 on an unreadable bundle or any error finding, else 0."""
    from .bundle.validate import format_validation, validate_bundle
    try:
        summary = validate_bundle(bundle)
    except USER_ERRORS as err:
        _fail(err)
    _print_json(summary) if as_json else typer.echo(format_validation(summary))
    if summary["errors"]:
        raise typer.Exit(code=2)


@bundle_app.command("template")
def bundle_template(modality: str = typer.Option(..., "--modality", help="geometry, deformation, contact_texture or sound"),
                    out: Path = typer.Option(..., "--out", help="bundle directory (or .zip) to write")):
    """Write a minimal valid bundle of one modality, with a README.md explaining every file and field."""
    from .bundle.template import write_template
    from .outdir import claim_output
    try:
        with claim_output(out, whole=True):    # writable and ours first (physcan.outdir)
            path = write_template(modality.replace("-", "_"), out)
    except USER_ERRORS as err:
        _fail(err)
    typer.echo(f"wrote {path} (see its README.md); next: physcan bundle validate {path}")


@app.command()
def validate(model: Path = typer.Argument(..., help="behavior model (.glb)"),
             bundle: Path = typer.Argument(..., help="the scan bundle with held-out measurements"),
             as_json: bool = typer.Option(False, "--json", help="print the figures as JSON")):
    """Predict the bundle's held-out measurements from the model and report the error per modality."""
    from .bundle import read_bundle
    from .modelfile import read_model
    from .progress import rich_progress
    from .validation import validate_model
    try:
        with rich_progress(enabled=not as_json) as stage:
            result = validate_model(read_model(model), read_bundle(bundle), progress=stage("validate"))
    except USER_ERRORS as err:
        _fail(err)
    if as_json:
        _print_json(result)
        return
    for name, figures in result.items():
        typer.echo(f"{name}:")
        for key, value in figures.items():
            if isinstance(value, list) and len(value) > 3:
                value = f"{len(value)} entries (see --json)"
            typer.echo(f"  {key}: {value}")


@app.command()
def report(model: Path = typer.Argument(..., help="behavior model (.glb)"),
           bundle: Optional[Path] = typer.Argument(None, help="its scan bundle (adds validation and measured data)"),
           out: Path = typer.Option(..., "--out", help="directory for index.html and the PNG figures")):
    """Write an HTML page with the paper's figures for judging a scan."""
    from .bundle import read_bundle
    from .modelfile import read_model
    from .progress import rich_progress
    from .report import write_report
    from .outdir import claim_output
    try:
        pages = ("index.html", "geometry.png", "deformation.png", "contact_texture.png", "sound.png")
        with claim_output(out, is_dir=True, names=pages), rich_progress() as stage:
            page = write_report(read_model(model), read_bundle(bundle) if bundle else None, out,
                                progress=stage("report"))
    except USER_ERRORS as err:
        _fail(err)
    typer.echo(f"wrote {page}")


def _parse_where(text: str):
    """A vertex id ("42") or a point in metres ("0.01,0.02,0.1")."""
    parts = [p for p in text.split(",") if p.strip()]
    try:
        if len(parts) == 1:
            return int(parts[0])
        if len(parts) == 3:
            return tuple(float(p) for p in parts)
    except ValueError:
        pass
    raise PhyscanError(f"{text!r}: expected a vertex id (e.g. 42) or a point x,y,z in metres (e.g. 0.01,0,0.12)")


@app.command()
def render(model: Path = typer.Argument(..., help="behavior model (.glb) with sound"),
           out: Path = typer.Option(..., "--out", help="WAV file to write"),
           impact: Optional[str] = typer.Option(None, "--impact", help="strike at a vertex id or a point x,y,z (m)"),
           scrape: Optional[Path] = typer.Option(None, "--scrape", help="CSV of t,x,y,z (s, m): a contact path to scrape along"),
           speed: float = typer.Option(1.0, "--speed", help="impact speed, m/s"),
           hardness: str = typer.Option("hard", "--hardness", help="striker: metal, hard, wood, plastic, rubber, felt, or E* in Pa"),
           normal_force: float = typer.Option(1.0, "--normal-force", help="scrape normal force, N"),
           fs: float = typer.Option(44100.0, "--fs", help="sample rate, Hz"),
           duration: float = typer.Option(1.5, "--duration", help="impact length, s"),
           wavetable: Optional[Path] = typer.Option(
               None, "--wavetable", help="with --scrape: a WAV of a contact recorded at --table-speed, "
               "pitch-shifted to the contact speed (FoleyAutomatic) instead of the AR roughness"),
           table_speed: float = typer.Option(0.1, "--table-speed", help="the wave-table's recording speed, m/s"),
           play: bool = typer.Option(False, "--play", help="also play the result on the audio output device"),
           residual: bool = typer.Option(True, "--residual/--no-residual", help="impact: also play the model's residual (noise) model when it has one; --no-residual plays the modes alone (as the browser viewer does today)")):
    """Render an impact or a scrape of the model to a WAV file (paper §7)."""
    from .modelfile import read_model
    from .sound.render import render_impact_wav, render_scrape_wav, render_wavetable_scrape
    if (impact is None) == (scrape is None):
        _fail(PhyscanError("give exactly one of --impact VERTEX|x,y,z and --scrape PATH.csv"))
    if wavetable is not None and scrape is None:
        _fail(PhyscanError("--wavetable drives a scrape: give --scrape PATH.csv with it"))
    from .outdir import claim_output
    try:
        with claim_output(out):    # writable and ours before rendering (physcan.outdir)
            m = read_model(model)
            if impact is not None:
                try:
                    hard = float(hardness)
                except ValueError:
                    hard = hardness
                y = render_impact_wav(m, _parse_where(impact), out, speed_m_s=speed, hardness=hard, fs=fs,
                                      duration_s=duration, residual=residual)
            elif wavetable is not None:
                from .sound.wavetable import read_wavetable
                table = read_wavetable(wavetable, reference_speed_m_s=table_speed)
                y = render_wavetable_scrape(m, scrape, out, table, normal_force=normal_force, fs=fs)
            else:
                y = render_scrape_wav(m, scrape, out, normal_force=normal_force, fs=fs)
    except USER_ERRORS as err:
        _fail(err)
    from .sound.wav import PEAK_DBFS
    peak = float(abs(y).max())
    typer.echo(f"wrote {out}: {len(y) / fs:.2f} s, peak {peak:.3g} Pa; normalised: the peak sits at {PEAK_DBFS:g} dBFS "
               f"(full scale = {peak / 10 ** (PEAK_DBFS / 20) if peak > 0 else 1.0:.4g} Pa, recorded in the WAV's comment)")
    if play:
        from .sound.playback import play as play_samples
        try:
            play_samples(y, int(fs))
        except RuntimeError as err:       # no device: the WAV is written, say why it is silent
            typer.echo(f"not played: {err}", err=True)


@bundle_app.command("import-sound")
def bundle_import_sound(mesh: Path = typer.Argument(..., help="the object's mesh (PLY/OBJ/STL/glTF, metres)"),
                        tap: list[str] = typer.Option(..., "--tap", help="AUDIO=VERTEX or AUDIO=x,y,z (m), AUDIO a WAV/FLAC/OGG file; repeat the option per tap"),
                        background: Optional[Path] = typer.Option(None, "--background", help="audio of the room with no tap (default: noise from the taps)"),
                        t0: str = typer.Option("onset", "--t0", help="model t = 0: 'onset' (taps) or 'start' (impulse responses from the first sample)"),
                        out: Path = typer.Option(..., "--out", help="bundle directory (or .zip) to write"),
                        impulse: Optional[float] = typer.Option(None, "--impulse", help="tap impulse in N·s if known (else gains are relative)"),
                        mic_gain: float = typer.Option(1.0, "--mic-gain", help="microphone calibration: Pa at digital full scale")):
    """Build a scan bundle from your own recordings of taps (a pen, a phone and a mesh)."""
    from .bundle.import_sound import import_sound
    try:
        taps = []
        for t in tap:
            wav, sep, where = t.rpartition("=")
            if not sep or not wav:
                raise PhyscanError(f"--tap {t!r}: expected WAV=VERTEX or WAV=x,y,z")
            taps.append((Path(wav), _parse_where(where)))
        from .outdir import claim_output
        with claim_output(out, whole=True):    # writable and ours before reading (physcan.outdir)
            path = import_sound(mesh, taps, background, out, impulse_n_s=impulse, gain_pa_per_full_scale=mic_gain, t0=t0)
    except USER_ERRORS as err:
        _fail(err)
    typer.echo(f"wrote {path}; next: physcan fit {path} --out MODEL.glb")


@app.command()
def view(model: Path = typer.Argument(..., help="behavior model (.glb) to open"),
         port: int = typer.Option(0, "--port", min=0, max=65535, help="port on 127.0.0.1 (0: any free port)"),
         no_browser: bool = typer.Option(False, "--no-browser", help="only print the URL")):
    """Serve the interactive viewer on localhost: tap, poke and rub the model, hear and see it."""
    from .viewer import serve_viewer
    try:
        url, server = serve_viewer(model, port=port, open_browser=not no_browser)
    except USER_ERRORS as err:
        _fail(err)
    typer.echo("press Ctrl-C to stop")
    try:
        server.thread.join()
    except KeyboardInterrupt:
        server.shutdown()
        server.server_close()


# The model foundry's commands (physcan/foundry/commands.py; imported last: it uses the helpers above).
from .foundry.commands import foundry_app  # noqa: E402
app.add_typer(foundry_app, name="foundry")


def main() -> None:  # pragma: no cover - console entry
    app()


if __name__ == "__main__":  # pragma: no cover
    sys.exit(app())
