"""examples/sweep-slurm.sh with its scheduler stubbed: every array task run
in turn with the variables Slurm sets, its parts merged by `tt sweep merge`,
against the sweep run in one piece."""

import os
import re
import subprocess

import pytest

SMALL = "--grid alpha=0.1:0.5:4 --grid gamma=0.8:1.3:3 --t-end 2 --rtol 1e-8"


@pytest.fixture
def script(workspace):
    return workspace / "examples" / "sweep-slurm.sh"


def environment(**variables):
    """This process's environment without any Slurm variable of its own, and
    `variables`."""
    env = {k: v for k, v in os.environ.items() if not k.startswith("SLURM_")}
    env.pop("TT_SWEEP_ARGS", None)
    env.update(variables)
    return env


def array_task(script, folder, task, count, **variables):
    return subprocess.run(
        ["bash", str(script)],
        cwd=folder,
        env=environment(
            SLURM_ARRAY_TASK_ID=str(task),
            SLURM_ARRAY_TASK_COUNT=str(count),
            SLURM_CPUS_PER_TASK="1",
            **variables,
        ),
        capture_output=True,
        text=True,
    )


def test_the_array_jobs_parts_merge_into_the_unsharded_sweep(cli, script, tmp_path):
    (tmp_path / "parts").mkdir()
    for task in (1, 2, 3):
        done = array_task(script, tmp_path, task, 3, TT=str(cli), TT_SWEEP_ARGS=SMALL)
        assert done.returncode == 0, done.stderr
    parts = sorted((tmp_path / "parts").glob("part-*.csv"))
    assert [p.name for p in parts] == ["part-1.csv", "part-2.csv", "part-3.csv"]
    for k, part in enumerate(parts, start=1):
        assert part.read_text().splitlines()[0].endswith(f" --shard {k}/3")
    merge = subprocess.run(
        [str(cli), "sweep", "merge", *map(str, parts), "--output", "merged.csv"],
        cwd=tmp_path, capture_output=True, text=True,
    )
    assert merge.returncode == 0, merge.stderr
    whole = subprocess.run(
        [str(cli), "sweep", *SMALL.split(), "--output", "whole.csv"],
        cwd=tmp_path, capture_output=True, text=True,
    )
    assert whole.returncode == 0, whole.stderr
    merged = (tmp_path / "merged.csv").read_text().splitlines()
    expected = (tmp_path / "whole.csv").read_text().splitlines()
    assert len(expected) == 2 + 12  # the definition, the header, 4 x 3 runs
    for line, (got, want) in enumerate(zip(merged, expected), start=1):
        assert got == want, f"line {line}"
    assert len(merged) == len(expected)


def test_by_default_the_script_runs_the_figures_sweep_in_its_arrays_parts(script, tmp_path, workspace):
    # a stand-in for tt that writes down how it was called
    calls = tmp_path / "calls"
    stub = tmp_path / "tt-stub"
    stub.write_text(f'#!/bin/bash\nprintf "%s\\n" "$@" > {calls}\n')
    stub.chmod(0o755)
    text = script.read_text()
    array = re.search(r"^#SBATCH --array=1-(\d+)$", text, re.M)
    cpus = re.search(r"^#SBATCH --cpus-per-task=(\d+)$", text, re.M)
    assert array and cpus
    count = int(array.group(1))
    done = subprocess.run(
        ["bash", str(script)], cwd=tmp_path, capture_output=True, text=True,
        env=environment(SLURM_ARRAY_TASK_ID="3", SLURM_ARRAY_TASK_COUNT=str(count),
                        SLURM_CPUS_PER_TASK=cpus.group(1), TT=str(stub)),
    )
    assert done.returncode == 0, done.stderr
    figure = "--grid alpha=0.05:0.6:100 --grid gamma=0.7:1.4:100 --rtol 1e-8"
    assert calls.read_text().split() == [
        "sweep", *figure.split(), "--threads", cpus.group(1), "--shard", f"3/{count}",
        "--output", "parts/part-3.csv",
    ]
    # the sweep of the figure docs/sweeps.md shows
    assert f"sweep {figure} --output phase.csv" in (workspace / "docs" / "sweeps.md").read_text()


def test_without_slurms_variables_the_script_says_what_it_needs(script, tmp_path):
    done = subprocess.run(["bash", str(script)], cwd=tmp_path, capture_output=True, text=True,
                          env=environment(TT="false"))
    assert done.returncode != 0
    assert "SLURM_ARRAY_TASK_ID" in done.stderr and "sbatch" in done.stderr
