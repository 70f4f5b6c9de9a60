#!/usr/bin/env bash
# Makes the seed corpora in fuzz/corpus (committed; run again after a format change):
#   scenario_fuzz     the shipped scenarios, and damaged copies (cut short, a tab, a key twice)
#   idl_schema_fuzz   idl/tecs.idl, and damaged copies (cut short, an unknown type, a loop)
#   cdr_decoder_fuzz  real samples of every topic, from a 5 s crawl recorded by tecs launch
#   mcap_reader_fuzz  small recordings of that run's first messages, each compression, whole,
#                     cut short and with a byte changed (fuzz/corpus_tool.cpp)
#   bash fuzz/make_corpus.sh BUILD_DIR FUZZ_BUILD_DIR   (a plain build for tecs, the fuzz build's corpus_tool)
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
tecs=$1/bin/tecs
tool=$2/bin/corpus_tool
out=$top/fuzz/corpus
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
rm -rf "$out"
mkdir -p "$out"/{scenario_fuzz,idl_schema_fuzz,cdr_decoder_fuzz,mcap_reader_fuzz}

for f in "$top"/scenarios/*.yaml; do
  name=$(basename "$f" .yaml)
  cp "$f" "$out/scenario_fuzz/$name.yaml"
  head -c $(( $(wc -c < "$f") / 2 )) "$f" > "$out/scenario_fuzz/${name}_cut.yaml"
  sed '0,/^  mass_kg/s/^  /\t/' "$f" > "$out/scenario_fuzz/${name}_tab.yaml"
  sed '0,/^name:.*/s//&\nname: twice/' "$f" > "$out/scenario_fuzz/${name}_key_twice.yaml"
done
idl=$top/idl/tecs.idl
cp "$idl" "$out/idl_schema_fuzz/tecs.idl"
head -c $(( $(wc -c < "$idl") / 3 )) "$idl" > "$out/idl_schema_fuzz/tecs_cut.idl"
sed '0,/long long tick;/s//wide tick;/' "$idl" > "$out/idl_schema_fuzz/tecs_unknown_type.idl"
printf 'module m { struct A { sequence<A> a; }; };\n' > "$out/idl_schema_fuzz/recursive.idl"

# A 5 s crawl (50 ticks, the crawl starting at 1 s), recorded.
sed -e 's/^  duration_s: [0-9.]*/  duration_s: 5/' -e 's/^  start_s: [0-9.]*/  start_s: 1/' \
  "$top/scenarios/crawl_1km_to_5km.yaml" > "$work/short.yaml"
"$tecs" launch "$work/short.yaml" --out "$work/run" > "$work/launch.log" 2>&1 || { tail -5 "$work/launch.log"; exit 1; }
"$tool" cdr "$work/run/recording.mcap" "$out/cdr_decoder_fuzz"
"$tool" mcap "$work/run/recording.mcap" "$out/mcap_reader_fuzz"
du -sh "$out"/*
