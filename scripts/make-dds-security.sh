#!/usr/bin/env bash
# Makes the DDS Security artefacts gazecast's programs use (docs/security.md): a CA, an identity certificate and
# private key per role, a signed governance document and a signed permissions document per role, and the same
# files arranged as SROS2 enclaves for ROS 2 nodes. openssl only.
set -euo pipefail

usage() {
  cat <<'EOF'
usage: scripts/make-dds-security.sh [options] OUT_DIR

Writes DDS Security credentials for Fast DDS's builtin plugins (PKI-DH, Access-Permissions, AES-GCM-GMAC):
  OUT_DIR/ca.cert.pem                CA certificate (identity CA and permissions CA)
  OUT_DIR/ca.key.pem                 CA private key (only when the CA is generated here)
  OUT_DIR/governance.xml, .p7s       domain governance (and its S/MIME signed form)
  OUT_DIR/<role>/cert.pem, key.pem   identity certificate and private key of a role
  OUT_DIR/<role>/permissions.xml, .p7s
  OUT_DIR/enclaves/<role>/           SROS2 enclave: identity_ca.cert.pem, permissions_ca.cert.pem, cert.pem,
                                     key.pem, governance.p7s, permissions.p7s (ROS_SECURITY_KEYSTORE=OUT_DIR,
                                     ROS_SECURITY_ENCLAVE_OVERRIDE=/<role>)
Roles: server, sensor, robot, logger, viz (the gazecast programs) and ros2 (a ROS 2 node that reads
forecast, status, objects and assist).

options:
  --ca-cert FILE   use a site's CA certificate instead of generating a development CA
  --ca-key FILE    the private key of --ca-cert (both or neither; env GAZECAST_CA_CERT / GAZECAST_CA_KEY
                   do the same). An encrypted key's passphrase is read from env GAZECAST_CA_PASS if set,
                   else asked for once on the terminal. The CA must sign with ecdsa-with-SHA256 or
                   sha256WithRSAEncryption (what PKI-DH accepts); an intermediate CA is given as a bundle
                   file: the intermediate's certificate first, then the chain up to the root.
  --org O          organisation (O=) of the identity certificates (default: gazecast)
  --country C      country (C=) of the identity certificates (default: NL)
  --ca-days N      validity of a generated CA, in days (default: 3650)
  --days N         validity of identity certificates and permission grants, in days (default: 730)
  --domains MIN-MAX  DDS domain ids the governance covers and the grants allow (default: 0-230; Cyclone
                   DDS 0.10 rejects documents naming ids above 230, its own and a remote participant's)
  --force          write into an existing non-empty OUT_DIR (files this script makes are replaced)
  -h, --help       this text

Subjects are "CN=gazecast-<role>,O=<org>,C=<country>"; each permissions grant names its certificate's subject
in RFC 2253 order, read back from the issued certificate. Private keys are unencrypted, mode 600.
EOF
}

die() { echo "make-dds-security.sh: $*" >&2; exit 1; }

ROLES=(server sensor robot logger viz ros2)
ca_cert="${GAZECAST_CA_CERT:-}"
ca_key="${GAZECAST_CA_KEY:-}"
org=gazecast
country=NL
ca_days=3650
days=730
domain_min=0
domain_max=230
force=0
out_dir=""

while [[ $# -gt 0 ]]; do
  case "$1" in
    --ca-cert) ca_cert="${2:?--ca-cert needs a file}"; shift 2 ;;
    --ca-key) ca_key="${2:?--ca-key needs a file}"; shift 2 ;;
    --org) org="${2:?--org needs a value}"; shift 2 ;;
    --country) country="${2:?--country needs a value}"; shift 2 ;;
    --ca-days) ca_days="${2:?--ca-days needs a number}"; shift 2 ;;
    --days) days="${2:?--days needs a number}"; shift 2 ;;
    --domains)
      [[ "${2:-}" =~ ^([0-9]+)-([0-9]+)$ ]] || die "--domains takes MIN-MAX, e.g. 0-230"
      domain_min="${BASH_REMATCH[1]}"; domain_max="${BASH_REMATCH[2]}"; shift 2 ;;
    --force) force=1; shift ;;
    -h|--help) usage; exit 0 ;;
    -*) echo "make-dds-security.sh: unknown option $1" >&2; usage >&2; exit 2 ;;
    *)
      [[ -z "$out_dir" ]] || { echo "make-dds-security.sh: one OUT_DIR only" >&2; exit 2; }
      out_dir="$1"; shift ;;
  esac
done

[[ -n "$out_dir" ]] || { usage >&2; exit 2; }
command -v openssl >/dev/null || die "openssl not found"
[[ "$days" =~ ^[0-9]+$ && "$ca_days" =~ ^[0-9]+$ ]] || die "--days and --ca-days take whole numbers"
(( domain_min <= domain_max && domain_max <= 232 )) || die "--domains: need MIN <= MAX <= 232"
if [[ -n "$ca_cert" || -n "$ca_key" ]]; then
  [[ -n "$ca_cert" && -n "$ca_key" ]] || die "--ca-cert and --ca-key go together"
  [[ -r "$ca_cert" ]] || die "cannot read $ca_cert"
  [[ -r "$ca_key" ]] || die "cannot read $ca_key"
fi

passin=()
if [[ -n "$ca_cert" ]]; then
  # An encrypted site key: ask for its passphrase once (not once per openssl call) unless the env has it.
  if [[ -z "${GAZECAST_CA_PASS:-}" ]] && ! openssl pkey -in "$ca_key" -passin pass: -noout 2>/dev/null; then
    [[ -t 0 ]] || die "$ca_key is encrypted: set GAZECAST_CA_PASS"
    read -r -s -p "passphrase of $ca_key: " GAZECAST_CA_PASS; echo >&2
    export GAZECAST_CA_PASS
  fi
  if [[ -n "${GAZECAST_CA_PASS:-}" ]]; then passin=(-passin env:GAZECAST_CA_PASS); fi
  # the key must belong to the certificate, and PKI-DH accepts only these signature algorithms
  cert_pub="$(openssl x509 -in "$ca_cert" -noout -pubkey)" || die "$ca_cert is not a PEM certificate"
  key_pub="$(openssl pkey -in "$ca_key" "${passin[@]}" -pubout)" || die "cannot read the key $ca_key"
  [[ "$cert_pub" == "$key_pub" ]] || die "$ca_key is not the key of $ca_cert"
  ca_text="$(openssl x509 -in "$ca_cert" -noout -text)"
  sigalg="$(sed -n '/Signature Algorithm:/{s/^ *Signature Algorithm: *//;p;q}' <<<"$ca_text")"
  case "$sigalg" in
    ecdsa-with-SHA256|sha256WithRSAEncryption) ;;
    *) echo "make-dds-security.sh: warning: the CA signs with $sigalg; Fast DDS's PKI-DH accepts" \
            "ecdsa-with-SHA256 or sha256WithRSAEncryption" >&2 ;;
  esac
fi
if [[ -e "$out_dir" && ! -d "$out_dir" ]]; then die "$out_dir exists and is not a directory"; fi
if [[ -d "$out_dir" && -n "$(ls -A "$out_dir")" && "$force" -ne 1 ]]; then
  die "$out_dir is not empty (pass --force to overwrite)"
fi

umask 077
mkdir -p "$out_dir"
chmod 755 "$out_dir"
out_dir="$(cd "$out_dir" && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

written=()
note() { written+=("$1"); }

new_ec_key() {  # new_ec_key FILE: an ECDSA P-256 key (the curve PKI-DH supports), PKCS#8 PEM, mode 600
  openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:prime256v1 -pkeyopt ec_param_enc:named_curve \
    -out "$1" 2>/dev/null
  chmod 600 "$1"
}

# --- the CA -------------------------------------------------------------------------------------------------
cat >"$tmp/ext.cnf" <<'EOF'
[req]
distinguished_name = dn
prompt = no
[dn]
[v3_ca]
basicConstraints = critical, CA:TRUE
# digitalSignature: the same key signs the governance and permissions documents (S/MIME verification checks it)
keyUsage = critical, keyCertSign, cRLSign, digitalSignature
subjectKeyIdentifier = hash
[v3_identity]
basicConstraints = critical, CA:FALSE
keyUsage = critical, digitalSignature
subjectKeyIdentifier = hash
authorityKeyIdentifier = keyid:always
EOF

if [[ -n "$ca_cert" ]]; then
  cp "$ca_cert" "$out_dir/ca.cert.pem"
  chmod 644 "$out_dir/ca.cert.pem"
  rm -f "$out_dir/ca.key.pem"  # a key left by an earlier generated run would not match this CA
  ca_key_used="$ca_key"
  note "ca.cert.pem (copied from $ca_cert)"
else
  new_ec_key "$out_dir/ca.key.pem"
  openssl req -x509 -new -config "$tmp/ext.cnf" -extensions v3_ca -key "$out_dir/ca.key.pem" -sha256 \
    -days "$ca_days" -subj "/C=$country/O=$org/CN=gazecast development CA" -out "$out_dir/ca.cert.pem"
  chmod 644 "$out_dir/ca.cert.pem"
  ca_key_used="$out_dir/ca.key.pem"
  note "ca.cert.pem, ca.key.pem (new development CA, $ca_days days)"
fi
ca_file="$out_dir/ca.cert.pem"

sign_smime() {  # sign_smime IN OUT: S/MIME clear-signed with the CA (what the Access-Permissions plugin verifies)
  openssl smime -sign -text -md sha256 -in "$1" -out "$2" -signer "$ca_file" -inkey "$ca_key_used" \
    "${passin[@]}"
  chmod 644 "$2"
  openssl smime -verify -text -in "$2" -CAfile "$ca_file" -out /dev/null 2>/dev/null \
    || die "the signature of $2 does not verify against $ca_file"
}

# --- governance ---------------------------------------------------------------------------------------------
# One domain rule for the domain ids of --domains. Element order matters to Fast DDS 2.9's parser, and it requires
# liveliness_protection_kind in the domain rule and enable_liveliness_protection in each topic rule.
# Nothing may follow </domain_access_rules>, not even a comment ("Only permitted one domain_access_rules tag").
topic_rule() {  # topic_rule EXPRESSION
  cat <<EOF
        <topic_rule>
          <topic_expression>$1</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
EOF
}
{
  cat <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains>
        <id_range>
          <min>$domain_min</min>
          <max>$domain_max</max>
        </id_range>
      </domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>ENCRYPT</rtps_protection_kind>
      <topic_access_rules>
EOF
  topic_rule 'rt/gazecast/*'
  topic_rule '*'
  cat <<'EOF'
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
EOF
} >"$out_dir/governance.xml"
chmod 644 "$out_dir/governance.xml"
sign_smime "$out_dir/governance.xml" "$out_dir/governance.p7s"
note "governance.xml, governance.p7s"

# --- what each role may do (topic names as on the wire; ROS 2 sees /gazecast/<name>) ----------------------
g=rt/gazecast
ros2_infra=(ros_discovery_info rt/rosout rt/parameter_events 'rq/*' 'rr/*')
publishes() {
  case "$1" in
    sensor) echo "$g/gaze $g/hands $g/objects" ;;
    server) echo "$g/forecast $g/status" ;;
    robot) echo "$g/assist" ;;
    logger|viz) echo "" ;;
    ros2) echo "${ros2_infra[*]}" ;;
  esac
}
subscribes() {
  case "$1" in
    sensor) echo "" ;;
    server) echo "$g/gaze $g/hands $g/objects $g/status" ;;  # status: the other servers sharing the devices
    robot) echo "$g/forecast $g/objects" ;;
    logger) echo "$g/hands $g/gaze $g/objects $g/forecast $g/status $g/assist" ;;
    viz) echo "$g/hands $g/gaze $g/objects $g/forecast" ;;
    ros2) echo "$g/forecast $g/status $g/objects $g/assist ${ros2_infra[*]}" ;;
  esac
}
topics_block() {  # topics_block publish|subscribe TOPIC...
  local kind="$1"; shift
  [[ $# -gt 0 ]] || return 0
  echo "        <$kind>"
  echo "          <topics>"
  local t
  for t in "$@"; do echo "            <topic>$t</topic>"; done
  echo "          </topics>"
  echo "        </$kind>"
}

not_before="$(date -u -d '-1 day' +%Y-%m-%dT%H:%M:%S)"
not_after="$(date -u -d "+$days days" +%Y-%m-%dT%H:%M:%S)"

for role in "${ROLES[@]}"; do
  dir="$out_dir/$role"
  mkdir -p "$dir"
  chmod 755 "$dir"
  new_ec_key "$dir/key.pem"
  openssl req -new -config "$tmp/ext.cnf" -key "$dir/key.pem" -sha256 \
    -subj "/C=$country/O=$org/CN=gazecast-$role" -out "$tmp/$role.csr"
  openssl x509 -req -in "$tmp/$role.csr" -CA "$ca_file" -CAkey "$ca_key_used" "${passin[@]}" \
    -set_serial "0x$(openssl rand -hex 16)" -sha256 -days "$days" \
    -extfile "$tmp/ext.cnf" -extensions v3_identity -out "$dir/cert.pem" 2>/dev/null
  chmod 644 "$dir/cert.pem"
  openssl verify -CAfile "$ca_file" "$dir/cert.pem" >/dev/null || die "$dir/cert.pem does not verify"
  # The grant's subject as Fast DDS compares it: RFC 2253, most specific first (CN=..., O=..., C=...).
  subject="$(openssl x509 -in "$dir/cert.pem" -noout -subject -nameopt RFC2253,-esc_msb)"
  subject="${subject#subject=}"

  # shellcheck disable=SC2046  # word splitting of the topic lists is intended
  {
    cat <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="gazecast-$role">
      <subject_name>$subject</subject_name>
      <validity>
        <not_before>$not_before</not_before>
        <not_after>$not_after</not_after>
      </validity>
      <allow_rule>
        <domains>
          <id_range>
            <min>$domain_min</min>
            <max>$domain_max</max>
          </id_range>
        </domains>
EOF
    topics_block publish $(publishes "$role")
    topics_block subscribe $(subscribes "$role")
    cat <<'EOF'
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
EOF
  } >"$dir/permissions.xml"
  chmod 644 "$dir/permissions.xml"
  sign_smime "$dir/permissions.xml" "$dir/permissions.p7s"
  note "$role/cert.pem, $role/key.pem ($subject), $role/permissions.xml, $role/permissions.p7s"

  # SROS2 enclave (what rmw_fastrtps_cpp reads from ROS_SECURITY_KEYSTORE/enclaves/<enclave>/)
  enc="$out_dir/enclaves/$role"
  mkdir -p "$enc"
  chmod 755 "$out_dir/enclaves" "$enc"
  cp "$ca_file" "$enc/identity_ca.cert.pem"
  cp "$ca_file" "$enc/permissions_ca.cert.pem"
  cp "$dir/cert.pem" "$enc/cert.pem"
  cp "$dir/key.pem" "$enc/key.pem"
  cp "$out_dir/governance.p7s" "$enc/governance.p7s"
  cp "$dir/permissions.p7s" "$enc/permissions.p7s"
  chmod 644 "$enc"/*.pem "$enc"/*.p7s
  chmod 600 "$enc/key.pem"
  note "enclaves/$role/{identity_ca.cert.pem,permissions_ca.cert.pem,cert.pem,key.pem,governance.p7s,permissions.p7s}"
done

echo "make-dds-security.sh: wrote into $out_dir:"
for w in "${written[@]}"; do echo "  $w"; done
echo "grants valid $not_before .. $not_after (UTC); identity certificates $days days"
