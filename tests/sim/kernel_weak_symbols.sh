#!/bin/sh
# The batch kernels' objects hold no weak (inline, template) function that code built for
# plain x86-64 could be linked to: every weak symbol of a width-16, width-8 or width-4
# kernel object names that kernel's xsimd architecture (width 16: also its own tag,
# batch_detail::avx512bw_pair), is the kernel itself (plant_batch_kernel<P, W>) or the C++
# personality reference. A weak symbol of another name (an inline member of a
# settings struct, a std::string member of an error path) is compiled with the kernel's
# -m flags, and the linker may pick that copy for every caller (docs/batch-backend.md
# "Vector width": RigSettings::operator== was one). ctest batch_kernel_weak_symbols.
#
#   kernel_weak_symbols.sh NM "object;object;..."     (exit 1 and the symbols when one is found)
nm=$1
objects=$2
status=0
checked=0
IFS=';'
for o in $objects; do
  case "$o" in
    *_w16.cpp.o | *_w8.cpp.o | *_w4.cpp.o) ;;
    *) continue ;;
  esac
  checked=$((checked + 1))
  bad=$("$nm" -C --defined-only "$o" | grep -E '^[0-9a-f]+ [WVu] ' |
        grep -v -e 'xsimd::' -e 'batch_detail::avx512bw_pair' -e ' DW\.ref\.__gxx_personality_v0$' -e ' void smctune::plant_batch_kernel<')
  if [ -n "$bad" ]; then
    echo "$o: weak symbols compiled with the kernel's -m flags and not named by its xsimd architecture:"
    echo "$bad"
    status=1
  fi
done
echo "checked $checked kernel objects (widths 16, 8 and 4)"
exit $status
