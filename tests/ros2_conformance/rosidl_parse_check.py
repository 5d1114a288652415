#!/usr/bin/python3
"""rosidl's own parsers over the wire's .msg files, the way rosidl_generate_interfaces reads them.

    rosidl_parse_check.py <package> <work dir> <msg file>... --reject <msg file>...

Each file before --reject must pass, in order:
  1. rosidl_adapter.parser.parse_message_file (the .msg grammar: names, types, constants);
  2. rosidl translate --to idl (rosidl_cli's translate API, rosidl_adapter's msg->idl
     translator: what rosidl_generate_interfaces runs first);
  3. rosidl_parser.parser.parse_idl_file on that IDL (what every generator reads), whose
     message has the .msg's fields and constants, in order.
Each file after --reject (mutated fixtures) must be refused by one of these steps. Exit 0
only when all hold; every refusal is printed with rosidl's message.
"""
import os
import pathlib
import shutil
import sys

from rosidl_adapter.parser import parse_message_file
from rosidl_cli.command.translate.api import translate
from rosidl_parser.definition import IdlLocator, Message
from rosidl_parser.parser import parse_idl_file


def check(package, work, path):
    """Runs the three steps; returns (None, summary) or (step, error)."""
    try:
        spec = parse_message_file(package, path)
    except Exception as e:  # InvalidSpecification, NameError, InvalidValue and kin
        return 'parse_message_file', '%s: %s' % (type(e).__name__, e)
    src = pathlib.Path(work) / 'src' / 'msg'
    src.mkdir(parents=True, exist_ok=True)
    shutil.copy(path, src / os.path.basename(path))
    out = pathlib.Path(work) / 'idl'
    try:
        idl_files = translate(package_name=package,
                              interface_files=['%s:msg/%s' % (src.parent, os.path.basename(path))],
                              output_format='idl', output_path=out)
    except Exception as e:
        return 'rosidl translate --to idl', '%s: %s' % (type(e).__name__, e)
    if len(idl_files) != 1:
        return 'rosidl translate --to idl', 'expected one IDL file, got %r' % (idl_files,)
    # "<output path>:<relative path>", the form interface files are named in.
    prefix, _, rel = str(idl_files[0]).rpartition(':')
    if not prefix or pathlib.Path(prefix).resolve() != out.resolve():
        return 'rosidl translate --to idl', 'unexpected output %s' % idl_files[0]
    try:
        idl = parse_idl_file(IdlLocator(out, rel))
    except Exception as e:
        return 'parse_idl_file', '%s: %s' % (type(e).__name__, e)
    messages = idl.content.get_elements_of_type(Message)
    if len(messages) != 1:
        return 'parse_idl_file', '%d messages in %s' % (len(messages), rel)
    m = messages[0]
    got_fields = [member.name for member in m.structure.members]
    want_fields = [f.name for f in spec.fields]
    if got_fields != want_fields:
        return 'parse_idl_file', 'members %s, the .msg has %s' % (got_fields, want_fields)
    got_constants = [c.name for c in m.constants]
    want_constants = [c.name for c in spec.constants]
    if got_constants != want_constants:
        return 'parse_idl_file', 'constants %s, the .msg has %s' % (got_constants, want_constants)
    return None, '%d fields, %d constants' % (len(got_fields), len(got_constants))


def main(argv):
    if len(argv) < 4 or '--reject' not in argv:
        sys.stderr.write(__doc__)
        return 2
    package, work = argv[1], argv[2]
    cut = argv.index('--reject')
    accept, reject = argv[3:cut], argv[cut + 1:]
    if not accept or not reject:
        sys.stderr.write('need files to accept and fixtures to reject\n')
        return 2
    shutil.rmtree(work, ignore_errors=True)
    ok = True
    accepted = rejected = 0
    for i, path in enumerate(accept):
        step, what = check(package, os.path.join(work, 'accept%d' % i), path)
        if step is None:
            print('accepted %s: %s' % (os.path.basename(path), what))
            accepted += 1
        else:
            print('FAIL: %s refused by %s: %s' % (path, step, what))
            ok = False
    for i, path in enumerate(reject):
        step, what = check(package, os.path.join(work, 'reject%d' % i), path)
        if step is None:
            print('FAIL: mutated fixture %s accepted (%s): the check cannot tell' % (path, what))
            ok = False
        else:
            print('rejected fixture %s by %s: %s' % (os.path.basename(path), step, what))
            rejected += 1
    print('%s: %d/%d files accepted, %d/%d mutated fixtures rejected'
          % ('PASS' if ok else 'FAIL', accepted, len(accept), rejected, len(reject)))
    return 0 if ok else 1


if __name__ == '__main__':
    sys.exit(main(sys.argv))
