# Conda environment of every rule (snakemake --use-conda). The versions match pyproject.toml;
# tiresnow itself is installed from this checkout (editable, so numba's on-disk cache lives in
# the package and survives between jobs).
name: tiresnow
channels:
  - conda-forge
  - nodefaults
dependencies:
  - python >=3.11,<3.14
  - numpy >=1.26,<2.6
  - numba >=0.68,<0.69
  - scipy >=1.13,<2
  - pandas >=2.2,<4
  - pyarrow
  - statsmodels >=0.14,<0.16
  - matplotlib-base >=3.8,<4
  - pyyaml >=6,<7
  - jsonschema >=4.20,<5
  - tqdm >=4.66,<5                   # the CLI's progress bar
  - bayesian-optimization >=3.4,<4   # calibrate_snow only (pyproject extra "calibrate")
  - pip
  - pip:
      - rerun-sdk >=0.41,<0.42
      - -e ../..
