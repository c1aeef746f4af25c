# smctune_add_plant_kernels(<target> HEADER <header> PLANT <class template>)
#
# The batch backend of a plant type (docs/user-plants.md): adds to <target> one generated
# translation unit per vector width (16: two AVX-512 registers, 8: AVX-512, 4: AVX2 + FMA,
# 2: SSE2), each compiled
# with its own instruction-set flags and defining smctune::plant_batch_kernel<PLANT, W>,
# the kernels register_plant<PLANT> (sim/register_plant.hpp) links to. HEADER is the file
# that defines PLANT (a path, relative to the calling directory, or an include name);
# PLANT its fully qualified name without template arguments, e.g. user::Furuta. The
# built-in plants are compiled by this same function (smctune's CMakeLists.txt).
# -ffp-contract=off: no fused multiply-add, so every width runs the same per-lane
# arithmetic. Build them optimised (the example's Release default): at -O0 a compiler may
# emit out-of-line copies of inline non-template functions (a plant's constructor, a
# law's factory) compiled with wide-vector flags, which the linker may then keep for the
# scalar path too. Never with -ffast-math (it turns isfinite into true).
function(smctune_add_plant_kernels target)
  set(template ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/plant_batch_kernel.cpp.in)
  # xsimd (Debian libxsimd-dev, header-only): the kernels' vector type.
  find_path(SMCTUNE_XSIMD_INCLUDE_DIR xsimd/xsimd.hpp REQUIRED)
  target_include_directories(${target} PRIVATE ${SMCTUNE_XSIMD_INCLUDE_DIR})
  cmake_parse_arguments(K "" "HEADER;PLANT" "" ${ARGN})
  if(NOT K_HEADER OR NOT K_PLANT)
    message(FATAL_ERROR "smctune_add_plant_kernels(${target} HEADER <file> PLANT <class template>): both are required")
  endif()
  set(header ${K_HEADER})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${K_HEADER})
    set(header ${CMAKE_CURRENT_SOURCE_DIR}/${K_HEADER})
  endif()
  string(MAKE_C_IDENTIFIER "${K_PLANT}" plant_id)
  set(SMCTUNE_PLANT ${K_PLANT})
  set(SMCTUNE_PLANT_HEADER ${header})
  set(x86 FALSE)
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
    set(x86 TRUE)
  endif()
  foreach(width 16 8 4 2)
    set(SMCTUNE_WIDTH ${width})
    set(SMCTUNE_KERNEL_ID ${plant_id}_w${width})
    if(width EQUAL 16 OR width EQUAL 8)
      set(SMCTUNE_WIDTH_ENABLED XSIMD_WITH_AVX512BW)
      set(flags -mavx512f -mavx512cd -mavx512dq -mavx512bw)
    elseif(width EQUAL 4)
      set(SMCTUNE_WIDTH_ENABLED XSIMD_WITH_FMA3_AVX2)
      set(flags -mavx2 -mfma)
    else()
      set(SMCTUNE_WIDTH_ENABLED XSIMD_WITH_SSE2)
      set(flags)
    endif()
    if(NOT x86)
      set(flags)
    endif()
    set(unit ${CMAKE_CURRENT_BINARY_DIR}/smctune_plant_kernels/${SMCTUNE_KERNEL_ID}.cpp)
    configure_file(${template} ${unit} @ONLY)
    target_sources(${target} PRIVATE ${unit})
    set_source_files_properties(${unit} TARGET_DIRECTORY ${target} PROPERTIES COMPILE_OPTIONS "${flags};-ffp-contract=off")
  endforeach()
endfunction()
