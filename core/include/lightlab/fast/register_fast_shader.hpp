#pragma once
/// \file register_fast_shader.hpp
/// Plugs the fast path into core's renderImage as ShadingImpl::Fast (`lightlab render --impl fast`).
namespace lightlab::fast {

/// Registers the fast path with registerPixelShader(ShadingImpl::Fast, ...). It uses
/// optionsFromEnvironment(): $LIGHTLAB_FAST_VARIANT selects an approximation, $LIGHTLAB_SIMD caps
/// the instruction set. Safe to call more than once.
void registerFastShader();

}  // namespace lightlab::fast
