#!/bin/sh
# check_mpi_study.sh CLI MPI PROJECT SCRATCH [EXTRA STUDY OPTIONS...]
# The study through tmsarch-cli (one process) and through tmsarch-mpi on
# P = 1, 2, 3 ranks: the same files, results.json and every other result
# byte for byte (run.json holds timings and the report the time of day).
cli=$1 mpi=$2 project=$3 scratch=$4
shift 4
mpirun=$(command -v mpirun || command -v mpiexec || true)
if [ -z "$mpirun" ]; then
  echo "mpirun not found (install openmpi-bin): skipped"
  exit 77
fi
set -e
rm -rf "$scratch" && mkdir -p "$scratch"
args="--project $project --sequences 10 --seed 4 --no-pdf $*"
"$cli" study $args --threads 1 --out "$scratch/single" >/dev/null 2>"$scratch/single.log" || test $? -eq 1
for p in 1 2 3; do
  "$mpirun" --allow-run-as-root --oversubscribe -n $p "$mpi" $args --out "$scratch/ranks-$p" \
    >"$scratch/ranks-$p.out" 2>"$scratch/ranks-$p.log" || test $? -eq 1 || {
    echo "tmsarch-mpi -n $p failed:"; cat "$scratch/ranks-$p.log"; exit 1; }
  cmp "$scratch/single/results.json" "$scratch/ranks-$p/results.json" || {
    echo "results.json differs for P = $p"; exit 1; }
  (cd "$scratch/single" && find . | sort) >"$scratch/single.files"
  (cd "$scratch/ranks-$p" && find . | sort) >"$scratch/ranks-$p.files"
  cmp "$scratch/single.files" "$scratch/ranks-$p.files" || { echo "other files for P = $p"; exit 1; }
  diff -r -x run.json -x report.html "$scratch/single" "$scratch/ranks-$p" >/dev/null || {
    echo "a result file differs for P = $p"; exit 1; }
  echo "P = $p: results.json identical ($(wc -c <"$scratch/ranks-$p/results.json") bytes)"
done
# With --uncertainty the robust front must be in the file that was compared.
case " $* " in *" --uncertainty "*)
  grep -q '"p_pareto"' "$scratch/single/results.json" || { echo "no robust front in results.json"; exit 1; } ;;
esac
case " $* " in *" --tune "*)
  grep -q '"tuned_front"' "$scratch/single/results.json" || { echo "no tuned front in results.json"; exit 1; } ;;
esac
echo ok
