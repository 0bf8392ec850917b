"""Rule dem_tire_sequence: the representative tire run at three recorded frames (the paper's
figure 15 kind), read back from its recording."""

from _helpers import logged, save_figure, study

RULE = "dem_tire_sequence"


def main(snakemake):
    with logged(snakemake) as log:
        from tiresnow.artifacts import check_recording
        from tiresnow.rigs.snapshot import read_frames, sequence_figure

        check_recording(snakemake.input.recording, study(snakemake))
        frames, mesh = read_frames(snakemake.input.recording, body="tire")
        fig = sequence_figure(frames, mesh, n=3, title=snakemake.params.title)
        save_figure(fig, snakemake.output.figure, snakemake.params.dpi)
        log.info("%d recorded frames, drew 3", len(frames))


if "snakemake" not in globals():
    from _helpers import standalone

    snakemake = standalone(RULE)
main(snakemake)
