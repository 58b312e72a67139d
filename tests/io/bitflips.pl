#!/usr/bin/perl
# Bit-flip cases for the robustness suite (tests/io/robustness.sh, issue 9 acceptance 1): one copy
# of DUMP per flipped bit, written to OUT_DIR, and a manifest line per copy on stdout:
#   FILE KIND LINE BYTE BIT EXPECT
# KIND is the line's kind in docs/dump-format.md section 1.1 terms (version, begin, end, end_marker,
# header, field, sample, gps, event); console lines are never flipped. EXPECT is what the flip must
# give: `error` (some diagnostic of severity error, so `bbx-parse --strict` exits 7) or `same`
# (the flip changes the case of a hex letter of a checksum, which the parser accepts in either case:
# the line still means the same, section 2).
#   MODE structural: every structural line (version, begin, end, end marker), one flip each, and
#               one flip per record kind (header, field, data) of each section; byte and bit picked
#               from the line number (deterministic, spread over payload and checksum).
#               Every bit of every byte of the structural lines is flipped in-process by
#               tests/parse/mutation_test.cpp; this mode takes them through the CLI.
#   MODE kinds: one flip per kind (the first line of the kind, a middle byte), for the tools that
#               run longer per dump.
#   bitflips.pl MODE DUMP OUT_DIR
use strict;
use warnings;

my ($mode, $dump, $out) = @ARGV;
open(my $fh, '<:raw', $dump) or die "$dump: $!";
my @lines = <$fh>;
close $fh;

my ($open, %header_left, $seen_end) = (undef);
my %header_count = (m => 17, g => 5, e => 4);  # docs/dump-format.md 6, 7, 13.6 (m: 18 in format 2)
my $format2 = grep { /^#\[bbx 2\]#\r?$/ } @lines;
$header_count{m} = 18 if $format2;

sub kind_of {
  my ($text) = @_;
  return 'console' if $seen_end;
  if ($text =~ /^#\[bbx \d+\]#$/) { return 'version'; }
  if ($text =~ /^#\[([a-z])$/) {
    $open = $1;
    $header_left{$1} = $header_count{$1} // 0;
    return 'begin';
  }
  if (defined $open && $text =~ /^$open\]#/) { undef $open; return 'end'; }
  if ($text eq '#[end]#') { $seen_end = 1; return 'end_marker'; }
  return 'console' unless defined $open && length $text;
  if ($open =~ /[flh]/) { return 'field'; }
  if ($header_left{$open}-- > 0) { return 'header'; }
  return { m => 'sample', g => 'gps', e => 'event' }->{$open} // 'console';
}

sub expect {
  my ($text, $byte, $bit) = @_;
  my $c = substr($text, $byte, 1);
  my $in_crc = $text =~ / \*[0-9A-Fa-f]{4}$/ && $byte >= length($text) - 4;
  return ($in_crc && $c =~ /[A-Fa-f]/ && $bit == 5) ? 'same' : 'error';
}

my (%done, $n);
for my $i (0 .. $#lines) {
  (my $text = $lines[$i]) =~ s/\r?\n$//;
  my $kind = kind_of($text);
  next if $kind eq 'console';
  my @flips;
  if ($mode eq 'kinds') {
    next if $done{$kind}++;
    push @flips, [int(length($text) / 2), 1];
  } else {
    next if $kind =~ /^(header|field|sample|gps|event)$/ && $done{($open // '') . $kind}++;
    push @flips, [($i * 7919) % length($text), $i % 8];
  }
  for my $f (@flips) {
    my ($byte, $bit) = @$f;
    my @copy = @lines;
    my $l = $copy[$i];
    substr($l, $byte, 1) = chr(ord(substr($l, $byte, 1)) ^ (1 << $bit));
    $copy[$i] = $l;
    my $name = sprintf('flip-%s-%04d-%02d-%d.txt', $kind, $i + 1, $byte, $bit);
    open(my $o, '>:raw', "$out/$name") or die "$out/$name: $!";
    print $o @copy;
    close $o;
    printf "%s %s %d %d %d %s\n", $name, $kind, $i + 1, $byte, $bit, expect($text, $byte, $bit);
    $n++;
  }
}
die "no line flipped in $dump\n" unless $n;
