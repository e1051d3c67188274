//! A [`Listing`] lowered to Cranelift's IR and compiled: one straight-line
//! function `(constants, state, outputs)`, every value in a virtual register
//! (Cranelift allocates the machine's), the constants loaded from their
//! array where first used, the outputs stored at the end.

use cranelift_codegen::ir::{AbiParam, FuncRef, InstBuilder, MemFlags, Value, types};
use cranelift_codegen::settings::{self, Configurable};
use cranelift_frontend::{FunctionBuilder, FunctionBuilderContext};
use cranelift_jit::{JITBuilder, JITModule};
use cranelift_module::{Linkage, Module, default_libcall_names};
use tt_symbolic::tape::{Code, Listing, Source};

use crate::error::JitError;

/// The signature of the compiled functions: the constants, the state, the
/// outputs.
pub(crate) type Entry = unsafe extern "C" fn(*const f64, *const f64, *mut f64);

/// `sin`, as the generated Rust computes it (`f64::sin_cos` is `sin` and `cos`).
extern "C" fn tt_sin(x: f64) -> f64 {
    x.sin()
}

/// `cos`, as the generated Rust computes it.
extern "C" fn tt_cos(x: f64) -> f64 {
    x.cos()
}

fn error(e: impl std::fmt::Display) -> JitError {
    JitError(e.to_string())
}

/// The byte offset of element `i` of an `f64` array.
fn offset(i: usize) -> Result<i32, JitError> {
    i.checked_mul(8)
        .and_then(|b| i32::try_from(b).ok())
        .ok_or_else(|| JitError(format!("an array too large for the code ({i} values)")))
}

/// A module for this processor, with `tt_sin` and `tt_cos` to call.
fn module() -> Result<JITModule, JitError> {
    let mut flags = settings::builder();
    flags.set("opt_level", "speed").map_err(error)?;
    // absolute addresses for the two functions the code calls
    flags.set("is_pic", "false").map_err(error)?;
    let isa = cranelift_native::builder()
        .map_err(error)?
        .finish(settings::Flags::new(flags))
        .map_err(error)?;
    let mut builder = JITBuilder::with_isa(isa, default_libcall_names());
    builder.symbol("tt_sin", tt_sin as *const u8);
    builder.symbol("tt_cos", tt_cos as *const u8);
    Ok(JITModule::new(builder))
}

/// The values of the registers as the function computes them.
struct Registers<'a> {
    values: Vec<Option<Value>>,
    constants: Value,
    flags: MemFlags,
    listing: &'a Listing,
}

impl Registers<'_> {
    /// Register `r`'s value: computed already, or a constant loaded now.
    fn get(&mut self, b: &mut FunctionBuilder, r: u32) -> Result<Value, JitError> {
        let r = r as usize;
        match self.values.get(r) {
            Some(Some(v)) => Ok(*v),
            Some(None) if r < self.listing.first => {
                let v = b
                    .ins()
                    .load(types::F64, self.flags, self.constants, offset(r)?);
                self.values[r] = Some(v);
                Ok(v)
            }
            _ => Err(JitError(format!("register {r} is read before written"))),
        }
    }
}

/// The function's body: inputs, instructions, outputs.
fn body(
    b: &mut FunctionBuilder,
    listing: &Listing,
    [constants, y, out]: [Value; 3],
    [sin, cos]: [FuncRef; 2],
) -> Result<(), JitError> {
    // the arrays are the caller's, aligned and in bounds (Native::eval)
    let flags = MemFlags::trusted();
    let mut regs = Registers {
        values: vec![None; listing.first + listing.instructions.len()],
        constants,
        flags: flags.with_readonly(),
        listing,
    };
    for &(r, source) in &listing.inputs {
        let v = match source {
            Source::State(i) => b.ins().load(types::F64, flags, y, offset(i)?),
            Source::Sin(i) | Source::Cos(i) => {
                let theta = b.ins().load(types::F64, flags, y, offset(i)?);
                let f = if matches!(source, Source::Sin(_)) {
                    sin
                } else {
                    cos
                };
                let call = b.ins().call(f, &[theta]);
                b.inst_results(call)[0]
            }
        };
        *regs
            .values
            .get_mut(r as usize)
            .ok_or_else(|| JitError(format!("input register {r} outside the file")))? = Some(v);
    }
    for (k, &(op, a, c)) in listing.instructions.iter().enumerate() {
        let x = regs.get(b, a)?;
        let v = match op {
            Code::Neg => b.ins().fneg(x),
            Code::InvSqrt => {
                let root = b.ins().sqrt(x);
                let one = b.ins().f64const(1.0);
                b.ins().fdiv(one, root)
            }
            Code::Add | Code::Sub | Code::Mul | Code::Div => {
                let z = regs.get(b, c)?;
                match op {
                    Code::Add => b.ins().fadd(x, z),
                    Code::Sub => b.ins().fsub(x, z),
                    Code::Mul => b.ins().fmul(x, z),
                    _ => b.ins().fdiv(x, z),
                }
            }
        };
        regs.values[listing.first + k] = Some(v);
    }
    for (j, &r) in listing.outputs.iter().enumerate() {
        let v = regs.get(b, r)?;
        b.ins().store(flags, v, out, offset(j)?);
    }
    b.ins().return_(&[]);
    Ok(())
}

/// Compiles `listing`: the module holding the code, and its entry.
pub(crate) fn compile(listing: &Listing) -> Result<(JITModule, Entry), JitError> {
    let mut module = module()?;
    let pointer = module.target_config().pointer_type();
    let mut ctx = module.make_context();
    for _ in 0..3 {
        ctx.func.signature.params.push(AbiParam::new(pointer));
    }
    let mut unary = module.make_signature();
    unary.params.push(AbiParam::new(types::F64));
    unary.returns.push(AbiParam::new(types::F64));
    let sin = module
        .declare_function("tt_sin", Linkage::Import, &unary)
        .map_err(error)?;
    let cos = module
        .declare_function("tt_cos", Linkage::Import, &unary)
        .map_err(error)?;
    let mut builder_context = FunctionBuilderContext::new();
    {
        let mut b = FunctionBuilder::new(&mut ctx.func, &mut builder_context);
        let block = b.create_block();
        b.append_block_params_for_function_params(block);
        b.switch_to_block(block);
        b.seal_block(block);
        let params: [Value; 3] = b
            .block_params(block)
            .try_into()
            .map_err(|_| JitError("the function has not three parameters".into()))?;
        let calls = [
            module.declare_func_in_func(sin, b.func),
            module.declare_func_in_func(cos, b.func),
        ];
        body(&mut b, listing, params, calls)?;
        b.finalize();
    }
    let id = module
        .declare_function("tape", Linkage::Local, &ctx.func.signature)
        .map_err(error)?;
    module.define_function(id, &mut ctx).map_err(error)?;
    module.clear_context(&mut ctx);
    module.finalize_definitions().map_err(error)?;
    let code = module.get_finalized_function(id);
    // SAFETY: `code` is the function just defined with the signature of
    // `Entry`: three pointer arguments in the platform's C convention (the
    // module's default), no result.
    let entry = unsafe { std::mem::transmute::<*const u8, Entry>(code) };
    Ok((module, entry))
}
