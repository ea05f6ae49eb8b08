/* Cortex-R5F start-up (ARM state): data big-endian, stack, FPU on
   (CPACR cp10/cp11, FPEXC.EN), .bss cleared, then rust_main. The .fpu line
   lets the assembler take vmsr. */
    .section .text.start, "ax"
    .global _start
    .arm
    .fpu vfpv3-d16
_start:
    setend be                   @ data big-endian (no-op if already)
    ldr sp, =_stack_top
    mrc p15, 0, r0, c1, c0, 2   @ CPACR: cp10/cp11 full access
    orr r0, r0, #(0xF << 20)
    mcr p15, 0, r0, c1, c0, 2
    isb
    mov r0, #0x40000000         @ FPEXC.EN
    vmsr fpexc, r0
    ldr r0, =__bss_start
    ldr r1, =__bss_end
    mov r2, #0
1:  cmp r0, r1
    strlo r2, [r0], #4
    blo 1b
    bl rust_main
    b .
