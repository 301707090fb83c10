"""campaigns/campaign.schema.json is a valid draft 2020-12 schema that accepts every shipped
campaign and the example of campaigns/README.md, refuses a misspelt key and a wrong type, and the
README's example runs as it stands (jamcampaign --dry-run).

Usage: campaign_schema_test.py SOURCE_DIR JAMCAMPAIGN. Exit 77 (skipped) without
python3-jsonschema."""
import glob
import json
import os
import re
import subprocess
import sys
import tempfile

try:
    import jsonschema
except ImportError:
    print("python3-jsonschema not installed (apt-get install python3-jsonschema, as "
          "scripts/test does): schema check skipped")
    sys.exit(77)

source, jamcampaign = sys.argv[1], sys.argv[2]
schema = json.load(open(os.path.join(source, "campaigns", "campaign.schema.json")))
jsonschema.Draft202012Validator.check_schema(schema)
validator = jsonschema.Draft202012Validator(schema)
failures = []


def errors(campaign):
    return [f"{'/'.join(map(str, e.absolute_path))}: {e.message}"
            for e in validator.iter_errors(campaign)]


campaigns = sorted(glob.glob(os.path.join(source, "campaigns", "*.json")) +
                   glob.glob(os.path.join(source, "campaigns", "studies", "*.json")) +
                   glob.glob(os.path.join(source, "bench", "campaigns", "*.json")) +
                   glob.glob(os.path.join(source, "tests", "campaign", "campaigns", "*.json")))
campaigns = [c for c in campaigns if not c.endswith("campaign.schema.json")]
assert len(campaigns) >= 10, campaigns
for path in campaigns:
    for e in errors(json.load(open(path))):
        failures.append(f"{path}: {e}")

readme = open(os.path.join(source, "campaigns", "README.md")).read()
blocks = re.findall(r"```json\n(.*?)```", readme, re.S)
assert blocks, "no json block in campaigns/README.md"
example = json.loads(blocks[0])  # a comment or an ellipsis fails here
for e in errors(example):
    failures.append(f"campaigns/README.md example: {e}")
with tempfile.TemporaryDirectory() as folder:
    path = os.path.join(folder, "example.json")
    json.dump(example, open(path, "w"))
    run = subprocess.run([jamcampaign, path, "--dry-run"], capture_output=True, text=True,
                         cwd=folder)
    if run.returncode != 0:
        failures.append(f"jamcampaign --dry-run refused the README example: {run.stderr}")
    if os.listdir(folder) != ["example.json"]:
        failures.append(f"--dry-run wrote {os.listdir(folder)}")

quick = json.load(open(os.path.join(source, "campaigns", "quick.json")))
misspelt = json.loads(json.dumps(quick))
misspelt["sets"][0]["stages"][1]["relax"]["max_step"] = 10
if not any("max_step" in e for e in errors(misspelt)):
    failures.append("a misspelt key (max_step) was accepted")
wrong = json.loads(json.dumps(quick))
wrong["sets"][0]["count"] = "six"
if not errors(wrong):
    failures.append("a count of \"six\" was accepted")

for f in failures:
    print("FAIL:", f)
print(f"{len(campaigns)} campaigns and the README example checked against the schema")
sys.exit(1 if failures else 0)
