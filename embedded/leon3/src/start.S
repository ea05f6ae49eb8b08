/* LEON3 start-up for QEMU leon3_generic: trap table, reset (PSR, WIM, TBR,
   stack, .bss, FSR), register-window overflow/underflow handlers
   (NWINDOWS = 8: %asr17 reads 0x107 on QEMU), a bad-trap reporter on the
   APBUART, and the two exits QEMU understands (status 0 / 134). */
    .section .text.trap_table, "ax"
    .global _start
    .align 4096
_start:
trap_table:
    sethi %hi(reset_handler), %g1       /* tt 0x00 */
    jmp %g1 + %lo(reset_handler)
    nop
    nop
    .rept 4                             /* tt 0x01..0x04 */
    ba bad_trap
    rd %tbr, %l3
    nop
    nop
    .endr
    ba window_overflow                  /* tt 0x05 */
    nop
    nop
    nop
    ba window_underflow                 /* tt 0x06 */
    nop
    nop
    nop
    .rept 249                           /* tt 0x07..0xff */
    ba bad_trap
    rd %tbr, %l3
    nop
    nop
    .endr
    .text
reset_handler:
    set 0x1FC0, %g1         /* PSR: EF | PIL=15 | S | PS, ET=0, CWP=0 */
    wr %g1, %psr
    nop; nop; nop
    mov 2, %g1              /* WIM: window 1 invalid */
    wr %g1, %wim
    set trap_table, %g1
    wr %g1, %tbr
    nop; nop; nop
    set _stack_top, %sp
    sub %sp, 96, %sp
    mov %g0, %fp
    set __bss_start, %g1
    set __bss_end, %g2
1:  cmp %g1, %g2
    bgeu 2f
    nop
    st %g0, [%g1]
    ba 1b
    add %g1, 4, %g1
2:  st %g0, [%sp + 64]
    ld [%sp + 64], %fsr     /* round to nearest, no FP traps */
    set 0x1FE0, %g1         /* ET=1 */
    wr %g1, %psr
    nop; nop; nop
    call rust_main
    nop
    ba qemu_exit_fail
    nop
window_overflow:            /* %l1/%l2 = PC/nPC of the trapped save */
    mov %wim, %l3
    mov %g1, %l7
    srl %l3, 1, %g1
    sll %l3, 7, %l4         /* NWINDOWS-1 */
    or %l4, %g1, %g1
    save
    mov %g1, %wim
    nop; nop; nop
    std %l0, [%sp + 0]
    std %l2, [%sp + 8]
    std %l4, [%sp + 16]
    std %l6, [%sp + 24]
    std %i0, [%sp + 32]
    std %i2, [%sp + 40]
    std %i4, [%sp + 48]
    std %i6, [%sp + 56]
    restore
    mov %l7, %g1
    jmp %l1
    rett %l2
window_underflow:
    mov %wim, %l3
    sll %l3, 1, %l4
    srl %l3, 7, %l5         /* NWINDOWS-1 */
    or %l5, %l4, %l5
    mov %l5, %wim
    nop; nop; nop
    restore
    restore
    ldd [%sp + 0], %l0
    ldd [%sp + 8], %l2
    ldd [%sp + 16], %l4
    ldd [%sp + 24], %l6
    ldd [%sp + 32], %i0
    ldd [%sp + 40], %i2
    ldd [%sp + 48], %i4
    ldd [%sp + 56], %i6
    save
    save
    jmp %l1
    rett %l2
bad_trap:                   /* prints "T" + tt in hex on the UART, then fails */
    srl %l3, 4, %l3
    and %l3, 0xff, %l3
    set 0x80000100, %l4
    mov 0x54, %l6           /* 'T' */
    st %l6, [%l4]
    mov 4, %l5
3:  srl %l3, %l5, %l6
    and %l6, 0xf, %l6
    cmp %l6, 10
    bl 4f
    add %l6, 0x30, %l6
    add %l6, 7, %l6
4:  st %l6, [%l4]
    subcc %l5, 4, %l5
    bge 3b
    nop
    mov 10, %l6
    st %l6, [%l4]
    ta 1                    /* ET=0 here: error mode, QEMU aborts */
    .global qemu_exit_ok
qemu_exit_ok:               /* QEMU's LEON3: "ta 0" with traps off = clean shutdown, status 0 */
    rd %psr, %g1
    andn %g1, 0x20, %g1
    wr %g1, %psr
    nop; nop; nop
    ta 0
    .global qemu_exit_fail
qemu_exit_fail:             /* any other trap with ET=0 = error mode: QEMU aborts, status 134 */
    rd %psr, %g1
    andn %g1, 0x20, %g1
    wr %g1, %psr
    nop; nop; nop
    ta 1
